arc(a,b,7) arc(b,a,7) arc(b,c,6) path(a,a,14) path(a,b,7) path(a,c,13) path(b,a,7) path(b,b,14) path(b,c,20) path(b,c,6)
