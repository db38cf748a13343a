% show.lp (plan) -- what knotasp reads back from a plan: the operation applied at each
% step (the states: horizon.lp, network.lp); once grasps are grounded (grasps.lp), who
% holds what and how it moves.  Operations are named afterwards, from the states (program
% part name(t), see state.lp), so the search never grounds names.

#show do/2.
#show use/2.
#show moved_by/4.
#show hold/2.
#show take/2.
#show step_value/2.
#show plan_value/2.
#show realizability_unit/1.
