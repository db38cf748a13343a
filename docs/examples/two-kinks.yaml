name: two-kinks
description: >
  Two loops one after the other along the rope, to be pulled out (docs/tutorial.md,
  step 8: with the extension two_loops.lp, in one operation).
initial: E_l-C1+a-C1+b-C2+a-C2+b-E_r
goal: E_l-E_r
