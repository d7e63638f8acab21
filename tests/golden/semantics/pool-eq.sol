b p(a) p(b)
