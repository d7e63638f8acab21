v(2). v(3). v(4).
prod(24).
succ_prod(25).
