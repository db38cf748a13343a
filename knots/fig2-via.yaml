name: fig2-via
description: >
  The Fig. 2 state raveled along the paper's example path of Fig. 6,
  S1 -> S2 -> S6 -> S5 -> S11 (RO_II(C4,C5), RO_IV(C1), RO_IV(C1), RO_I(C1)), given as
  via states, with a manipulator on the left end at the start. Neither end is fixed.
  With one manipulator the left end must be let go for RO_II and grasped again; with
  two, one hand keeps it while the other does RO_II (docs/criteria.md).
source: Wakamatsu et al., section 3 (Fig. 5, Fig. 6); the via states are the states of that path.
initial: E_l-C1+a-C2+b-C3-b-C4-a-C5+a-C1+b-C2+a-C5+b-C4-b-C3-a-E_r
via:
  - E_l-C1+a-C2+b-C3-b-C1+b-C2+a-C3-a-E_r
  - E_l-C1+b-C2-b-C1+a-C2-a-E_r
  - E_l-C1-b-C1-a-E_r
goal: E_l-E_r
grasped: [left]
