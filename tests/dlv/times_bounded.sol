prod(24) succ_prod(25) v(2) v(3) v(4)
