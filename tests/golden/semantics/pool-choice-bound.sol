a d(1)
a d(2)
b d(1)
b d(2)
