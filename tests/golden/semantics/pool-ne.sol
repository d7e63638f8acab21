q(a) q(b) q(c) r(a) r(b) r(c)
