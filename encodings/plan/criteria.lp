% criteria.lp -- how plans are ranked (paper section 5; docs/criteria.md).
%
% Levels, highest priority first (clingo compares the sums of the highest level,
% then the next, ...):
%   @4  N_t, the transitions.  One operation per step, so within one horizon every
%       plan has the same N_t; the horizon search (horizon.lp) makes it minimal, and
%       the ranking of --plans goes to a longer horizon only when a shorter one has
%       no plan left.
%   @3  N_c, the changes of grasping point: new grasps (take/2).
%   @2  realizability: the number of steps performed by a grasp set of
%       realizability 0.5 (doubtful/1).  With the table's values 1 and 0.5, fewest
%       doubtful steps is the highest product of the steps' realizabilities, which is
%       the measure knotasp reports.
%   @1  max N_m, the most manipulators needed at once (the paper's max{N_m}).
% The hard limit N_m <= manipulators is in grasps.lp.

#program base.

% type_rank(Type,R): the order of operation types for the tie-break below; other
% types rank last
type_rank("I",1).  type_rank("II",2).  type_rank("III",3).  type_rank("IV",4).

#program grasps(t).

% ---- Define: what the levels count ----------------------------------------------
% doubtful(t-1): the grasp set used at t-1 has realizability 0.5
doubtful(t-1) :- use(t-1,S), option(t-1,S,50).

% ---- Test: a tie-break, the operation of lower type for the same edit -------------
% RO_I(C1) and RO_IV(C1) delete the same loop at a free end: the same edit, so the
% same step.  Such a step is done by the operation of lower type, as the paper names
% it (for operations that delete one crossing and do nothing else).  A rule, not a
% #minimize level: proving a lowest level optimal means going through every plan
% tied on all the others.
% rank_of(T,O,R): operation O of the state at T has type rank R (others rank 5)
rank_of(t-1,O,R) :- op(t-1,O,Ty,_), type_rank(Ty,R).
rank_of(t-1,O,5) :- op(t-1,O,Ty,_), not type_rank(Ty,_).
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
#minimize { 1@2,t-1 : doubtful(t-1) }.

% n_m_ge(t-1,N): N >= 2 manipulators are needed at once during transition t-1 (one is
% needed by every graded step, so that level is left out)
n_m_ge(t-1,N) :- do(t-1,_), max_len(L), N = 2..L+1, #count{ K : grasping(t-1,K) } >= N.

#program criteria(h).

% max N_m of a plan of horizon h (every horizon has its own, under query(h)):
% n_m_reaches(h,N): some transition of the plan needs N >= 2 manipulators at once
n_m_reaches(h,N) :- n_m_ge(T,N), T < h.
#minimize { 1@1,h,N : n_m_reaches(h,N), query(h) }.
