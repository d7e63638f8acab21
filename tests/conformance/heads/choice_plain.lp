% A plain choice (no comparison) with bounds, for the DLV lowering.
p(1..3).
1 {q(X) : p(X)} 2.
