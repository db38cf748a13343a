name: figure-eight
description: The figure-eight knot (stopper knot), tied in one strand.
source: >
  Knot 4_1, Rolfsen table, DT code 4 6 8 2, as a signed Gauss code
  (U1-O2+U3+O1-U4-O3+U2+O4-) cut open before its first crossing; O is layer a,
  U layer b, and knot sign +1 is the paper's type '-'.
knot: 4_1
initial: E_l-C1+b-C2-a-C3-b-C1+a-C4+b-C3-a-C2-b-C4+a-E_r
goal: E_l-E_r
fixed: [left]
grasped: [right]
manipulators: 3
