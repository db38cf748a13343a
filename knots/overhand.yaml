name: overhand
description: >
  The paper's case study (section 6, Fig. 7): ravel a left-handed overhand knot to
  the straight rope. The left end is held by a fixture, a manipulator holds the
  right end at the start, three manipulators in all.
source: Wakamatsu et al., section 6, Fig. 7(a); layers as in the segment names of Table 2.
knot: 3_1 left
initial: E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r
goal: E_l-E_r
fixed: [left]
grasped: [right]
manipulators: 3
