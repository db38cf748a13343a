% cross_i.lp -- CO_I, the type-I crossing operation: the inverse of RO_I.
%
% Any segment K can be twisted into a loop.  The new crossing X has either type and
% its first passage either layer; these four choices put the loop on the left or the
% right of the segment, with the loop over or under.  Every result is realizable and
% RO_I(X) takes it back to the state at t.
% Effect: two passages of X are inserted, one after the other, into segment K.

#program step(t).

% ins(t,O,K,R,X,L): O inserts a passage of the new crossing X, layer L, into segment K
%                   as the R-th new passage from the segment's start
% new_sign(t,O,X,G): the new crossing X has the paper's type G
op(t,co_i(K,G,L),"I",crossing) :- seg(t,K), G = ("+";"-"), flip(L,_).
ins(t,co_i(K,G,L),K,1,new(1),L)  :- op(t,co_i(K,G,L),"I",crossing).
ins(t,co_i(K,G,L),K,2,new(1),L2) :- op(t,co_i(K,G,L),"I",crossing), flip(L,L2).
new_sign(t,co_i(K,G,L),new(1),G) :- op(t,co_i(K,G,L),"I",crossing).

#program region(t).

% the segment that is twisted into a loop
region(t,co_i(K,G,L),twisted,K) :- op(t,co_i(K,G,L),"I",crossing).
% the table is mirrored by the type of the new loop
ref_sign(t,co_i(K,G,L),G) :- op(t,co_i(K,G,L),"I",crossing).

#program name(t).

% CO_I(X): named by the new crossing, numbered as in the result
label(t,co_i(K,G,L),co_i(new(1))) :- op(t,co_i(K,G,L),"I",crossing).
