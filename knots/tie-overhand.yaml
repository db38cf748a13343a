name: tie-overhand
description: Knotting - tie the paper's overhand knot starting from the straight rope.
source: The reverse of the paper's case study (section 6, Fig. 7).
initial: E_l-E_r
goal: E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r
fixed: [left]
grasped: [right]
manipulators: 3
