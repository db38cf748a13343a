% criteria.lp -- how plans are ranked (paper section 5; docs/criteria.md).
%
% Levels, highest priority first (clingo compares the sums of the highest level,
% then the next, ...):
%   @4  N_t, the transitions.  One operation per step, so within one horizon every
%       plan has the same N_t; the horizon search (horizon.lp) makes it minimal, and
%       the ranking of --plans goes to a longer horizon only when a shorter one has
%       no plan left.
%   @3  N_c, the changes of grasping point: new grasps (take/2).
%   @2  realizability: the plan's realizability, the product of its steps' (below),
%       highest first.  knotasp prints this value, plan_value/2, as it is.
%   @1  max N_m, the most manipulators needed at once (the paper's max{N_m}).
% The hard limit N_m <= manipulators is in grasps.lp.

#program base.

% realizability_unit(U): a plan's realizability is computed in fixed point, in units
% of 1/U (clingo's arithmetic is on integers); values below 1/U count as 0
realizability_unit(10000000).
% plan_value(0,U): before any step the realizability is 1
plan_value(0,U) :- realizability_unit(U).

#program grasps(e).

% ---- Define: what the levels count ----------------------------------------------
% plan_value(S,R): the realizability of the steps before the state S, in units of
% 1/U: the product of the values of the grasp sets used (step_value/2, in percent,
% grasps.lp), rounded down at each step.  A step whose operation has no grasp data
% counts 1.
plan_value(T,R) :- taken(e), transition(e,S,T), plan_value(S,R0), step_value(S,V),
                   R = R0*V/100.
plan_value(T,R) :- taken(e), transition(e,S,T), plan_value(S,R), do(S,_), not graded(S).

#program tiebreak(s).

% ---- Test: a tie-break, the operation of lower type for the same edit -------------
% RO_I(C1) and RO_IV(C1) delete the same loop at a free end: the same edit, so the
% same step.  Such a step is done by the operation of lower type, as the paper names
% it (for operations that delete one crossing and do nothing else).  A rule, not a
% #minimize level: proving a lowest level optimal means going through every plan
% tied on all the others.
% rank_of(S,O,R): operation O of the state S has type rank R (type_rank/2,
% types.lp; types without one rank last)
rank_of(s,O,R) :- op(s,O,Ty,_), type_rank(Ty,R).
rank_of(s,O,R) :- op(s,O,Ty,_), not type_rank(Ty,_), unranked(R).
% deletes_one(S,O,C): O's whole edit is deleting crossing C
deletes_more(s,O) :- del(s,O,C), del(s,O,C2), C < C2.
deletes_one(s,O,C) :- del(s,O,C), not deletes_more(s,O), not swap(s,O,_),
                      not ins(s,O,_,_,_,_).
% outranked(S,O): an operation of lower type rank makes the same edit
outranked(s,O) :- deletes_one(s,O,C), deletes_one(s,O2,C), rank_of(s,O,R),
                  rank_of(s,O2,R2), R2 < R.
:- do(s,O), outranked(s,O).

#program hands(s).

% ---- Optimize ----------------------------------------------------------------------
#minimize { 1@4,s : do(s,_) }.
#minimize { 1@3,s,K : take(s,K) }.

% n_m_ge(S,N): N >= 2 manipulators are needed at once during the transition from the
% state S (one is needed by every graded step, so that level is left out)
n_m_ge(s,N) :- do(s,_), max_len(L), N = 2..L+1, #count{ K : grasping(s,K) } >= N.

#program criteria(h).

% max N_m of a plan of horizon h (every horizon has its own, under query(h)); the
% states of such a plan, plan_state/2 and last_state/2, come from the search
% (horizon.lp, network.lp).
% n_m_reaches(h,N): some transition of the plan needs N >= 2 manipulators at once
n_m_reaches(h,N) :- n_m_ge(S,N), plan_state(h,S).
#minimize { 1@1,h,N : n_m_reaches(h,N), query(h) }.
% the realizability of the plan, highest first (as U - R, fewest)
#minimize { U-R@2,h : plan_value(F,R), last_state(h,F), realizability_unit(U), query(h) }.
