\ A variable that appears only in the Bounds section, with the default bounds [0, inf).
\ The LP writer dropped it on write (54 columns became 53 after a round trip); found by
\ the lp_reader fuzz target.
Minimize
 obj: x + y
Subject To
 c1: x + y >= 1
Bounds
 0 <= ject
End
