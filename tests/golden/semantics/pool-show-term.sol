a b c(2) f(1) f(2)
