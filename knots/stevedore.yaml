name: stevedore
description: The stevedore knot, a stopper knot with one more turn than the figure-eight.
source: >
  Knot 6_1 (the closure of the stevedore knot), Rolfsen table, DT code 4 8 12 10 2 6,
  as a signed Gauss code (U1-O2+U3+O1-U4-O5-U6-O3+U2+O6-U5-O4-) cut open before its
  first crossing; O is layer a, U layer b, knot sign +1 is the paper's type '-'.
knot: 6_1 mirror
initial: E_l-C1+b-C2-a-C3-b-C1+a-C4+b-C5+a-C6+b-C3-a-C2-b-C6+a-C5+b-C4+a-E_r
goal: E_l-E_r
fixed: [left]
grasped: [right]
manipulators: 3
