% show.lp (plan) -- what knotasp reads back from a plan: the operation applied at each
% step and the state at every step.  Operations are named afterwards, from the states
% (program part name(t), see state.lp), so the search never grounds names.

#show do/2.
#show at/4.
#show sign/3.
