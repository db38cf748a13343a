name: square
description: >
  Two overhand knots of opposite handedness tied one after the other in one strand;
  the closure is the square knot (3_1 # mirror 3_1).
source: The paper's Fig. 7(a) overhand knot followed by its mirror image.
knot: "3_1 left # 3_1 right"
initial: E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-C4-a-C5-b-C6-a-C4-b-C5-a-C6-b-E_r
goal: E_l-E_r
fixed: [left]
grasped: [right]
manipulators: 3
