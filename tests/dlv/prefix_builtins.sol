eq(2) ge(2) ge(3) gt(3) le(1) le(2) lt(1,2) lt(1,3) lt(2,3) n(1) n(2) n(3) ne(1) ne(3)
