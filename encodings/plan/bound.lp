% bound.lp -- how much one operation can change the length of the walk.
%
% The planner proves "no shorter plan" faster when it knows that no operation changes
% the walk by more than D passages, change_bound(D): a plan of horizon t is then at
% most D*(t-T) passages away from the goal at step T (goal.lp), and knotasp does not
% even solve the horizons that this rules out.  A wrong D would cut real plans and
% make a false "optimal", so D is never taken from a declaration in an extension
% file.  It comes from one of two places:
%
%   builtin   the built-in operation files (ops/*.lp), and nothing else, are loaded:
%             no built-in operation changes the walk by more than 4 passages (RO_II
%             and CO_II delete / add two crossings; RO_I, RO_IV, CO_I, CO_IV one;
%             AO_III none: crossing_change/3 below).  knotasp reads this value,
%             when no extension file is loaded, and gives it to goal.lp as a fact;
%             a test derives the same value with the part below.
%   bound     any files: clingo derives the largest change itself, over generic walks
%             (below), in a Control of its own and within a time limit.  If the
%             optimum is not proven in time, knotasp uses no bound, searches every
%             shorter horizon in full, and says so.

#program builtin.

% crossing_change(F,Lo,Hi): every operation of the built-in file ops/F changes the
% crossing count by Lo..Hi.  A search bounded by crossing counts (knotasp's explicit
% search, a network with a crossing bound) loads a file only where its results can
% lie within the bound.  A test proves each range over every walk of up to 4
% crossings, as for change_bound below.
crossing_change("ravel_i.lp",-1,-1).    crossing_change("cross_i.lp",1,1).
crossing_change("ravel_ii.lp",-2,-2).   crossing_change("cross_ii.lp",2,2).
crossing_change("ravel_iv.lp",-1,-1).   crossing_change("cross_iv.lp",1,1).
crossing_change("arrange_iii.lp",0,0).

% writhe_change(F,W): every operation of the built-in file ops/F changes the split
% writhe (part writhe, below) by at most W, counted as the sum of the changes of its
% two parts: RO_I, RO_IV, CO_I and CO_IV add or delete one crossing, of type +1 or -1,
% met first above or below; RO_II and CO_II two of opposite types, both met first by
% the same strand on the same layer; AO_III swaps passages of different crossings and
% keeps every type.  With crossing_change/3 this bounds the transitions between two
% states from their crossing counts and split writhes (knotasp.rules.bound:
% TransitionBound).  A test proves each value over every walk of up to 4 crossings.
writhe_change("ravel_i.lp",1).    writhe_change("cross_i.lp",1).
writhe_change("ravel_ii.lp",0).   writhe_change("cross_ii.lp",0).
writhe_change("ravel_iv.lp",1).   writhe_change("cross_iv.lp",1).
writhe_change("arrange_iii.lp",0).

% change_bound(D): no operation changes the walk by more than D passages (two per
% crossing)
change_bound(2*D) :- D = #max{ |X| : crossing_change(_,X,_) ; |X| : crossing_change(_,_,X) }.

#program bound.
% The walks here are generic: every crossing met twice, once above and once below,
% with either type, numbered by first appearance, realizable or not.  They include
% every state of at most max_len(L) passages that a plan can visit, so the largest
% change found bounds every step of every plan, whatever the loaded files define.
% knotasp grounds base, bound, step(0), trans(1) and edit(1) (effects.lp carries out the
% operation chosen by horizon.lp's do/2) and reads the optimum of the #maximize.

% ---- Generate: a walk of M passages, M even ---------------------------------------
% len(0,M): the generic walk has M passages (state.lp)
1 { len(0,M) : M = 0..L, M \ 2 = 0 } 1 :- max_len(L).
% g_pos(0,P): position P is on the walk;  g_x(C): crossing C may exist
g_pos(0,1..M) :- len(0,M).
g_x(1..L/2)   :- max_len(L).
% at(0,P,C,L), sign(0,C,G): one passage per position, one type per crossing (state.lp)
1 { at(0,P,C,L) : g_x(C), flip(L,_) } 1 :- g_pos(0,P).
1 { sign(0,C,G) : G = ("+";"-") } 1 :- at(0,_,C,_).

% ---- Test: a state's walk -----------------------------------------------------------
% every crossing met twice, once above and once below
:- at(0,P,C,L), at(0,Q,C,L), P < Q.
:- at(0,P,C,L), flip(L,L2), not at(0,_,C,L2).
% crossings numbered 1..n by first appearance (as every state of a plan is): C+1
% first appears after C, and no later passage starts a new crossing out of turn
g_first(C,P) :- at(0,P,C,_), not g_earlier(C,P).
g_earlier(C,P) :- at(0,P,C,_), at(0,Q,C,_), Q < P.
:- g_first(C,P), g_first(C+1,Q), Q < P.
:- at(0,_,C,_), C > 1, not at(0,_,C-1,_).

% cross(0,O,U,G): as state.lp derives it from crossing/5
cross(0,O,U,G) :- at(0,O,C,a), at(0,U,C,b), sign(0,C,G).

% ---- Optimize: the largest change of length, |N - M|, over walks and operations ---
% size/2 is the length after the operation chosen at step 0 (effects.lp)
change(|N-M|) :- size(1,N), len(0,M).
#maximize { D : change(D) }.

#program writhe.
% The split writhe of the walk at step T (0: the generic walk of part bound; 1: the
% result of the operation chosen on it), a pair of sums: split(T,L,S), S the sum of
% the types (+1 for +, -1 for -) of the crossings whose first passage along the walk
% has layer L.  Their sum is the writhe; renumbering keeps both, and turning the rope
% over (flip) swaps them.  A test grounds this part with base, bound, step(0),
% trans(1) and edit(1) to prove writhe_change/2.

% w_later(T,P): the passage at position P is its crossing's second
w_later(T,P) :- at(T,P,C,_), at(T,Q,C,_), Q < P.
% w_first(T,C,L): crossing C is met first on layer L
w_first(T,C,L) :- at(T,P,C,L), not w_later(T,P).
w_value("+",1).  w_value("-",-1).
split(T,L,S) :- T = 0..1, len(T,_), flip(L,_),
                S = #sum{ V,C : w_first(T,C,L), sign(T,C,G), w_value(G,V) }.
% writhe_moved(W): the operation changed the split writhe by W (both parts' changes)
writhe_moved(|A1-A0| + |B1-B0|) :- split(0,a,A0), split(1,a,A1), split(0,b,B0),
                                   split(1,b,B1).
