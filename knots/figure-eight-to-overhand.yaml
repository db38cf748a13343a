name: figure-eight-to-overhand
description: >
  Convert a figure-eight knot into an overhand knot: a conversion between two knotted
  states, which needs crossing as well as raveling operations.
source: knots/figure-eight.yaml and knots/overhand.yaml.
initial: E_l-C1+b-C2-a-C3-b-C1+a-C4+b-C3-a-C2-b-C4+a-E_r
goal: E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r
fixed: [left]
grasped: [right]
manipulators: 3
