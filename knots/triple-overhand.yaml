name: triple-overhand
description: The triple overhand knot (an overhand with two more turns).
source: >
  Knot 7_2 (the closure of the triple overhand), Rolfsen table, DT code
  4 10 14 12 2 8 6, as a signed Gauss code
  (U1-O2-U3-O1-U4-O5-U6-O7-U2-O3-U7-O6-U5-O4-) cut open before its first crossing;
  O is layer a, U layer b, knot sign -1 is the paper's type '+'.
knot: 7_2 mirror
initial: E_l-C1+b-C2+a-C3+b-C1+a-C4+b-C5+a-C6+b-C7+a-C2+b-C3+a-C7+b-C6+a-C5+b-C4+a-E_r
goal: E_l-E_r
fixed: [left]
grasped: [right]
manipulators: 3
