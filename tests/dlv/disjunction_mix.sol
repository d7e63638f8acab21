a d
a e
a f
b
c
