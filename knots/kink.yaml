name: kink
description: A single loop (kink), removed by one type-I raveling operation.
source: The paper's Fig. 4(a-2), the crossed state of a type-I operation.
knot: unknot
initial: E_l-C1+a-C1+b-E_r
goal: E_l-E_r
manipulators: 2
