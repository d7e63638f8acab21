big(1) g(1) g(2) g(3) prod(1,6) prod(2,5) prod(3,1) prod2(1,4) prod2(2,3) prod2(3,1) v(1,2) v(1,3) v(2,5) w(1,2,a) w(1,2,b) w(2,3,a)
