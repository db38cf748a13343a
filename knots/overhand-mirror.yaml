name: overhand-mirror
description: The right-handed overhand knot, mirror image of the paper's case study.
source: The paper's Fig. 7(a) with every crossing type reversed (mirror image).
knot: 3_1 right
initial: E_l-C1-a-C2-b-C3-a-C1-b-C2-a-C3-b-E_r
goal: E_l-E_r
fixed: [left]
grasped: [right]
manipulators: 3
