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

#program grasps(t).

% ---- Define: what the levels count ----------------------------------------------
% plan_value(t,R): the realizability of steps 0..t-1, in units of 1/U: the product
% of the values of the grasp sets used (step_value/2, in percent, grasps.lp), rounded
% down at each step.  A step whose operation has no grasp data counts 1.
plan_value(t,R) :- plan_value(t-1,R0), step_value(t-1,V), R = R0*V/100.
plan_value(t,R) :- plan_value(t-1,R), do(t-1,_), not graded(t-1).

% ---- Test: a tie-break, the operation of lower type for the same edit -------------
% RO_I(C1) and RO_IV(C1) delete the same loop at a free end: the same edit, so the
% same step.  Such a step is done by the operation of lower type, as the paper names
% it (for operations that delete one crossing and do nothing else).  A rule, not a
% #minimize level: proving a lowest level optimal means going through every plan
% tied on all the others.
% rank_of(T,O,R): operation O of the state at T has type rank R (type_rank/2,
% types.lp; types without one rank last)
rank_of(t-1,O,R) :- op(t-1,O,Ty,_), type_rank(Ty,R).
rank_of(t-1,O,R) :- op(t-1,O,Ty,_), not type_rank(Ty,_), unranked(R).
% deletes_one(T,O,C): O's whole edit is deleting crossing C
deletes_more(t-1,O) :- del(t-1,O,C), del(t-1,O,C2), C < C2.
deletes_one(t-1,O,C) :- del(t-1,O,C), not deletes_more(t-1,O), not swap(t-1,O,_),
                        not ins(t-1,O,_,_,_,_).
% outranked(T,O): an operation of lower type rank makes the same edit
outranked(t-1,O) :- deletes_one(t-1,O,C), deletes_one(t-1,O2,C), rank_of(t-1,O,R),
                    rank_of(t-1,O2,R2), R2 < R.
:- do(t-1,O), outranked(t-1,O).

% ---- Optimize ----------------------------------------------------------------------
#minimize { 1@4,t-1 : do(t-1,_) }.
#minimize { 1@3,t-1,K : take(t-1,K) }.

% n_m_ge(t-1,N): N >= 2 manipulators are needed at once during transition t-1 (one is
% needed by every graded step, so that level is left out)
n_m_ge(t-1,N) :- do(t-1,_), max_len(L), N = 2..L+1, #count{ K : grasping(t-1,K) } >= N.

#program criteria(h).

% max N_m of a plan of horizon h (every horizon has its own, under query(h)):
% n_m_reaches(h,N): some transition of the plan needs N >= 2 manipulators at once
n_m_reaches(h,N) :- n_m_ge(T,N), T < h.
#minimize { 1@1,h,N : n_m_reaches(h,N), query(h) }.
% the realizability of the plan, highest first (as U - R, fewest)
#minimize { U-R@2,h : plan_value(h,R), realizability_unit(U), query(h) }.
