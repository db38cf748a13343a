% network.lp -- a plan over a known network of states: the shortest-path network that
% the explicit search found (knotasp/search/explicit.py; docs/planning.md), for
% ranking its plans by their grasps.  It replaces horizon.lp and goal.lp: every path
% through the network is a plan of the fewest transitions, so neither the horizon nor
% the goal is searched here.
%
% Input (facts given by knotasp):
%   node(S,T)          the state with index S is at step T of some plan (0 is the
%                      initial state); its crossing/5 and len/2 are given (state.lp)
%   transition(E,S,T)  transition E goes from state S to state T (effects.lp)
%   applied(E,O)       ... by operation O of S
%   query(H)           H is the horizon: the plans have H transitions
% knotasp grounds state(S) for every state, step(S), region(S), options(S) and hands(S)
% for every state before the last step, edit(E) and grasps(E) for every transition, and
% criteria(H).  The edit of every transition is known beforehand, so only the choice
% of the path and of the grasps is left to the solver.

#program base.

% ---- Generate: one path from the initial state to the last step ------------------
% on(S): the plan passes through state S
on(0).
% taken(E): transition E is a step of the plan; one out of every state on it
1 { taken(E) : transition(E,S,_) } 1 :- on(S), node(S,T), query(H), T < H.
on(T) :- taken(E), transition(E,_,T).
% do(S,O): operation O is applied to the state S (what grasps.lp grades)
do(S,O) :- taken(E), transition(E,S,_), applied(E,O).

#program criteria(h).

% the states of the plan (plan/criteria.lp): every state before the last step, and
% the one at the last step
plan_state(h,S) :- node(S,T), T < h.
last_state(h,S) :- node(S,h).
