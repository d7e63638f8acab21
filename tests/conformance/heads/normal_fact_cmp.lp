% A comparison fact that holds says nothing.
p(1).
1 < 2.
