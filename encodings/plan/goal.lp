% goal.lp -- the targets of a plan: via states in order, then the goal.
%
% Input (facts given by knotasp), for target I = 1..G (the vias in order, then the goal):
%   target(I,M)          target I has M passages
%   t_pair(I,P,Q)        in target I, positions P != Q are the two passages of a crossing
%   t_layer(I,P,L)       ... position P has layer L
%   t_sign(I,P,G)        ... position P is a passage of a crossing of type G
%   goal(G)              target G is the goal, the last one
%   alternative(G,J)     (a goal by knot type) the goal G is met by any of the targets
%                        J > G: G itself then has no target/2 facts, each J has them
% A state is a target when they agree after renumbering, or after renumbering and
% flipping every layer (docs/model.md section 2): the same pairs of positions, the same
% types at each position, and the same layers or all the opposite ones.

#program base.

% goal_len(G,M): the goal G (or one of its alternatives) has M passages
goal_len(G,M) :- goal(G), target(G,M).
goal_len(G,M) :- goal(G), alternative(G,J), target(J,M).

#program target(t).

% ---- Define: which targets the state at t is --------------------------------------
% mismatch(t,I): the state at t pairs, or types, the positions differently from target I
mismatch(t,I) :- t_pair(I,P,Q), at(t,P,C,_), not at(t,Q,C,_).
mismatch(t,I) :- t_sign(I,P,G), at(t,P,C,_), sign(t,C,G2), G != G2.
% layers_differ(t,I,same|flipped): some layer differs from target I as given / flipped
layers_differ(t,I,same)    :- t_layer(I,P,L), at(t,P,_,L2), L != L2.
layers_differ(t,I,flipped) :- t_layer(I,P,L), at(t,P,_,L).
% meets(t,I): the state at t is target I
meets(t,I) :- target(I,M), len(t,M), not mismatch(t,I), not layers_differ(t,I,same).
meets(t,I) :- target(I,M), len(t,M), not mismatch(t,I), not layers_differ(t,I,flipped).
meets(t,G) :- alternative(G,J), meets(t,J).

% reached(t,I): targets 1..I have been met in order at steps 0..t (the goal's
% alternatives are not targets of their own in that order)
reached(t,0).
reached(t,I) :- reached(t-1,I), t > 0.
reached(t,I) :- reached(t,I-1), meets(t,I), goal(G), I <= G.

% ---- Test: a shortest plan never comes back to a state ---------------------------
% A plan that meets the same state twice with the same targets met in between can
% be cut short, so it is never the shortest: forbidding it prunes the search and
% loses no plan of fewest transitions.
% progress(t,I): I targets, and not I+1, are met at steps 0..t
progress(t,I) :- reached(t,I), not reached(t,I+1).
% differ(T,t): the states at T < t are not the same state, even flipped (both are
% numbered by first appearance, so the same state has the same crossing numbers)
differ(T,t,V) :- len(T,M), len(t,M2), M != M2, T = 0..t-1, V = (same;flipped).
differ(T,t,V) :- sign(T,C,G), sign(t,C,G2), G != G2, V = (same;flipped).
differ(T,t,same)    :- at(T,P,C,L), not at(t,P,C,L), T < t.
differ(T,t,flipped) :- at(T,P,C,L), flip(L,L2), not at(t,P,C,L2), T < t.
:- progress(T,I), progress(t,I), T < t, not differ(T,t,same).
:- progress(T,I), progress(t,I), T < t, not differ(T,t,flipped).

#program check(t).

% ---- Test: at the horizon the state is the goal, every via met before it --------
% query(t): t is the current horizon (set by knotasp, released when t is too short)
% The goal must be the state at t itself: reached/2 remembers a target met at any
% earlier step, and a plan that meets the goal and leaves it again (X -> goal -> X)
% has not reached it.
#external query(t).
:- query(t), goal(G), not meets(t,G).
:- query(t), goal(G), not reached(t,G).
% With alternative goals, a plan that meets one of them after every via, before its
% last step, could stop there: it is not a plan of its horizon (for one goal state the
% no-return test above already says so).
:- query(t), goal(G), alternative(G,_), meets(T,G), reached(T,G-1), T < t.

% ---- Test (redundant): the goal's crossings are within reach ----------------------
% change_bound(D): no operation changes the walk by more than D passages (bound.lp;
% no fact, no such test).  At step T the state is then at most D*(t-T) passages away
% from the goal.  Implied by the goal test, but known to the solver early.
:- query(t), goal(G), target(G,MG), len(T,M), T = 0..t, change_bound(D),
   |M - MG| > D*(t-T).
% within(t,T): at step T the state is within reach of one of the alternative goals
within(t,T) :- goal(G), alternative(G,J), target(J,MG), len(T,M), T = 0..t,
               change_bound(D), |M - MG| <= D*(t-T).
:- query(t), goal(G), alternative(G,_), len(T,_), T = 0..t, change_bound(_),
   not within(t,T).
