% The products by hand: group 1 is 2*3, group 2 is 5, group 3 is empty (1); prod2 over (X,Y) pairs.
g(1). g(2). g(3).
v(1,2). v(1,3). v(2,5).
w(1,2,a). w(1,2,b). w(2,3,a).
prod(1,6). prod(2,5). prod(3,1).
prod2(1,4). prod2(2,3). prod2(3,1).
big(1).
