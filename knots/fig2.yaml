name: fig2
description: >
  The paper's five-crossing objective state of Fig. 2 and Fig. 5(a), raveled to the
  straight rope (Fig. 6 is its state transition network). Layers are omitted, as in
  the paper; knotasp infers them by planarity (two assignments, one state).
source: Wakamatsu et al., section 2 (Fig. 2) and section 3 (Fig. 5, Fig. 6).
initial: E_l-C1+-C2+-C3--C4--C5+-C1+-C2+-C5+-C4--C3--E_r
goal: E_l-E_r
