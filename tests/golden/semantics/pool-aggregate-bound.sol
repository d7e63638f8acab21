t(1) t(2) t(3) v w z(6)
