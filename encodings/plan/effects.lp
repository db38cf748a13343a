% effects.lp -- the state after an operation, from the state before it and the
% operation's edit.
%
% Every operation file states its effect as an edit of the walk (see show.lp):
%   del(T,O,C)          O deletes both passages of crossing C
%   swap(T,O,K)         O swaps the passages at positions K and K+1 (the swaps of one
%                       operation are disjoint, as AO_III's three are)
%   ins(T,O,K,R,X,L)    O puts a passage of the new crossing X (a term new(I)) with
%                       layer L into segment K, R-th of the new passages from its start
%   new_sign(T,O,X,G)   the new crossing X has type G
%
% A transition E takes one state to another (given by the search that loads this file:
% horizon.lp for a time step, network.lp for a known edge):
%   transition(E,S,T)   transition E goes from the state with index S to the state
%                       with index T
%   applied(E,O)        transition E applies operation O of the state S
% Program part edit(e) carries out the edit of transition e: swaps first, then
% deletions and insertions, giving each position of the new walk (acc/3), which is
% also where every old segment's rope goes (plan/grasps.lp).  Program part trans(t),
% for the horizon search, then renumbers the crossings 1..n by first appearance from
% E_l (docs/model.md section 1), so that step t is a state like any other and an
% operation is named by the same numbers as in `knotasp network`.

#program edit(e).

% ---- Define: the chosen edit, without the operation --------------------------------
% gone(e,C), swapped(e,K), put(e,K,R,X,L), put_sign(e,X,G): the edit of transition e
gone(e,C)         :- applied(e,O), transition(e,S,_), del(S,O,C).
swapped(e,K)      :- applied(e,O), transition(e,S,_), swap(S,O,K).
put(e,K,R,X,L)    :- applied(e,O), transition(e,S,_), ins(S,O,K,R,X,L).
put_sign(e,X,G)   :- applied(e,O), transition(e,S,_), new_sign(S,O,X,G).

% dropped(e,P): the passage at position P, after the swaps, belongs to a deleted
% crossing; every other position's passage is kept.  (Found from the deleted
% crossings' own passages, so that an edit costs a few atoms beside the walk's.)
dropped(e,P)   :- gone(e,C), transition(e,S,_), at(S,P,C,_),
                  not swapped(e,P), not swapped(e,P-1).
dropped(e,K)   :- gone(e,C), swapped(e,K), transition(e,S,_), at(S,K+1,C,_).
dropped(e,K+1) :- gone(e,C), swapped(e,K), transition(e,S,_), at(S,K,C,_).

% old_seg(e,K): segment K (0..M) of the state before e, and position K of its walk
% for K >= 1.  (In the horizon search its length is not known to the grounder, so
% this is one atom per segment any length allows.)
old_seg(e,K) :- transition(e,S,_), len(S,M), K = 0..M.
% n_put(e,K,N): N new passages go into segment K (put_into(e,K): some do; counted
% only there, so that an edit, which puts passages into a few segments, costs a few
% aggregates)
put_into(e,K)  :- put(e,K,_,_,_).
n_put(e,K,N)   :- put_into(e,K), N = #count{ R : put(e,K,R,_,_) }.
n_put(e,K,0)   :- old_seg(e,K), not put_into(e,K).

% acc(e,P,N): N passages of the new walk come from positions 1..P of the old one
% and from the insertions into its segments 0..P-1 (at most max_len(L): knotasp gives
% 2 x the crossing bound)
acc(e,0,0)     :- transition(e,S,_), len(S,_).
acc(e,P,N+I+1) :- acc(e,P-1,N), n_put(e,P-1,I), old_seg(e,P), P > 0, not dropped(e,P),
                  max_len(L), N+I+1 <= L.
acc(e,P,N+I)   :- acc(e,P-1,N), n_put(e,P-1,I), dropped(e,P), max_len(L), N+I <= L.

#program trans(t).

% ---- Define: the state at t, from the edit of transition t (horizon.lp) ------------
% size(t,N): the new walk has N passages.  A walk longer than max_len(L) (given by
% knotasp: 2 x the crossing bound) is not a state the plan may visit; bounding the
% positions here also keeps the grounding of every later step finite and small.
size(t,M-2*D+I) :- len(t-1,M), D = #count{ C : gone(t,C) },
                   I = #count{ K,R : put(t,K,R,_,_) }.
:- size(t,N), max_len(L), N > L.
len(t,N) :- size(t,N), max_len(L), N <= L.

% w(t,P,C,L): the walk of the state at t-1, after the swaps
w(t,P,C,L)   :- at(t-1,P,C,L), not swapped(t,P), not swapped(t,P-1).
w(t,K,C,L)   :- swapped(t,K), at(t-1,K+1,C,L).
w(t,K+1,C,L) :- swapped(t,K), at(t-1,K,C,L).

% raw(t,N,C,L): position N of the new walk, before renumbering; a new crossing X made
% by this transition is known as x(X) until it is renumbered
raw(t,N,C,L)      :- w(t,P,C,L), not dropped(t,P), acc(t,P,N).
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
