% effects.lp -- the state at t, from the state at t-1 and the operation done to it.
%
% Every operation file states its effect as an edit of the walk (see show.lp):
%   del(T,O,C)          O deletes both passages of crossing C
%   swap(T,O,K)         O swaps the passages at positions K and K+1 (the swaps of one
%                       operation are disjoint, as AO_III's three are)
%   ins(T,O,K,R,X,L)    O puts a passage of the new crossing X (a term new(I)) with
%                       layer L into segment K, R-th of the new passages from its start
%   new_sign(T,O,X,G)   the new crossing X has type G
% This file carries out that edit for the operation chosen by do/2: swaps first, then
% deletions and insertions; then it renumbers the crossings 1..n by first appearance
% from E_l (docs/model.md section 1), so that step t is a state like any other and an
% operation is named by the same numbers as in `knotasp network`.

#program trans(t).

% ---- Define: the chosen edit, without the operation --------------------------------
% gone(t,C), swapped(t,K), put(t,K,R,X,L), put_sign(t,X,G): the edit of do(t-1,_)
gone(t,C)         :- do(t-1,O), del(t-1,O,C).
swapped(t,K)      :- do(t-1,O), swap(t-1,O,K).
put(t,K,R,X,L)    :- do(t-1,O), ins(t-1,O,K,R,X,L).
put_sign(t,X,G)   :- do(t-1,O), new_sign(t-1,O,X,G).

% w(t,P,C,L): the walk of step t-1 after the swaps
w(t,P,C,L)   :- at(t-1,P,C,L), not swapped(t,P), not swapped(t,P-1).
w(t,K,C,L)   :- swapped(t,K), at(t-1,K+1,C,L).
w(t,K+1,C,L) :- swapped(t,K), at(t-1,K,C,L).

% kept(t,P) / dropped(t,P): the passage at P survives / belongs to a deleted crossing
kept(t,P)    :- w(t,P,C,_), not gone(t,C).
dropped(t,P) :- w(t,P,C,_), gone(t,C).

% old_seg(t,K): segment K (0..M) of the state at t-1.  (Its length is not known to
% the grounder, so this is one atom per segment any length allows, and the count
% below is ground once per segment, not once per segment and length.)
old_seg(t,K) :- len(t-1,M), K = 0..M.
% n_put(t,K,N): N new passages go into segment K of step t-1
n_put(t,K,N) :- old_seg(t,K), N = #count{ R : put(t,K,R,_,_) }.

% size(t,N): the new walk has N passages.  A walk longer than max_len(L) (given by
% knotasp: 2 x the crossing bound) is not a state the plan may visit; bounding the
% positions here also keeps the grounding of every later step finite and small.
size(t,M-2*D+I) :- len(t-1,M), D = #count{ C : gone(t,C) },
                   I = #count{ K,R : put(t,K,R,_,_) }.
:- size(t,N), max_len(L), N > L.
len(t,N) :- size(t,N), max_len(L), N <= L.

% acc(t,P,N): N passages of the new walk come from positions 1..P of the old one
% and from the insertions into its segments 0..P-1
acc(t,0,0) :- len(t-1,_).
acc(t,P,N+I+1) :- acc(t,P-1,N), n_put(t,P-1,I), kept(t,P), max_len(L), N+I+1 <= L.
acc(t,P,N+I)   :- acc(t,P-1,N), n_put(t,P-1,I), dropped(t,P), max_len(L), N+I <= L.

% raw(t,N,C,L): position N of the new walk, before renumbering; a new crossing X made
% by this transition is known as x(X) until it is renumbered
raw(t,N,C,L)      :- kept(t,P), w(t,P,C,L), acc(t,P,N).
raw(t,N+R,x(X),L) :- put(t,K,R,X,L), acc(t,K,N), max_len(M), N+R <= M.
raw_sign(t,C,G)    :- sign(t-1,C,G), not gone(t,C).
raw_sign(t,x(X),G) :- put_sign(t,X,G).

% ---- Define: renumbering by first appearance ---------------------------------------
% first(t,N): position N of the new walk is the first passage of its crossing
later(t,N) :- raw(t,N,C,_), raw(t,N2,C,_), N2 < N.
first(t,N) :- raw(t,N,_,_), not later(t,N).
% firsts(t,N,K): K crossings appear first at positions 1..N
firsts(t,0,0) :- len(t,_).
firsts(t,N,K+1) :- firsts(t,N-1,K), first(t,N), max_len(L), 2*(K+1) <= L.
firsts(t,N,K)   :- firsts(t,N-1,K), raw(t,N,_,_), not first(t,N).
% renum(t,C,K): crossing C of the new walk is numbered K
renum(t,C,K) :- raw(t,N,C,_), first(t,N), firsts(t,N,K).

% ---- Define: the state at t (what state(t) derives from crossing/5, see state.lp) ---
at(t,N,K,L) :- raw(t,N,C,L), renum(t,C,K).
sign(t,K,G) :- raw_sign(t,C,G), renum(t,C,K).
cross(t,O,U,G) :- at(t,O,C,a), at(t,U,C,b), sign(t,C,G).
