name: straight
description: The straight rope, no crossings. The initial state of every knotting task.
source: The paper's E_l-E_r (Wakamatsu et al., Fig. 5(b), Fig. 7(b)).
knot: unknot
initial: E_l-E_r
goal: E_l-E_r
