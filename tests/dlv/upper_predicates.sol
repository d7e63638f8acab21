"kevin alone" P(a) Small(c2) Strategic(c1) alone company(c1) company(c2)
