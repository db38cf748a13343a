name: double-overhand
description: The double overhand knot (an overhand with one more turn), a common stopper.
source: >
  Knot 5_2 (the closure of the double overhand), Rolfsen table, DT code 4 8 10 2 6,
  as a signed Gauss code (U1-O2-U3-O1-U4-O5-U2-O3-U5-O4-) cut open before its first
  crossing; O is layer a, U layer b, and knot sign -1 is the paper's type '+'.
knot: 5_2 mirror
initial: E_l-C1+b-C2+a-C3+b-C1+a-C4+b-C5+a-C2+b-C3+a-C5+b-C4+a-E_r
goal: E_l-E_r
fixed: [left]
grasped: [right]
manipulators: 3
