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
%   @0  when all else is equal, the operation of lower type (RO_I before RO_IV for a
%       loop at a free end), as the paper names such a step.
% The hard limit N_m <= manipulators is in grasps.lp.

#program base.

% type_rank(Type,R): the tie-break order of operation types; other types rank last
type_rank("I",1).  type_rank("II",2).  type_rank("III",3).  type_rank("IV",4).

#program grasps(t).

% doubtful(t-1): the grasp set used at t-1 has realizability 0.5
doubtful(t-1) :- use(t-1,S), do(t-1,O), grasp_option(t-1,O,S,50).
% op_rank(t-1,R): the rank of the operation type done at t-1
op_rank(t-1,R) :- do(t-1,O), op(t-1,O,Ty,_), type_rank(Ty,R).
op_rank(t-1,5) :- do(t-1,O), op(t-1,O,Ty,_), not type_rank(Ty,_).

#minimize { 1@4,t-1 : do(t-1,_) }.
#minimize { 1@3,t-1,K : take(t-1,K) }.
#minimize { 1@2,t-1 : doubtful(t-1) }.
#minimize { R@0,t-1 : op_rank(t-1,R) }.

#program criteria(h).

% max N_m of a plan of horizon h (every horizon has its own, under query(h)):
% n_m_reaches(h,N): some transition of the plan needs N or more manipulators
n_m_reaches(h,N) :- n_m(T,X), T < h, N = 1..X.
#minimize { 1@1,h,N : n_m_reaches(h,N), query(h) }.
