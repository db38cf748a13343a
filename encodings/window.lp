% window.lp -- what knotasp reads back when it wants only the results of a bounded
% crossing count: the atoms of show.lp, for those operations alone.
%
% A search bounded by crossing counts (the explicit search, a network with a crossing
% bound) asks, for the state at t, only for the results of Lo..Hi crossings.  The
% rules still match every operation; this file leaves the others out of the model,
% so that knotasp does not read their effects back (a state of 6 crossings has about
% 200 CO_II operations of seven shown atoms each).  knotasp loads it in place of
% show.lp when it gives a window.
%
% Input
%   window(t,Lo,Hi)  the results wanted from the state at t have Lo..Hi crossings

#program step(t).

% n_after(t,O,N): the result of operation O has N crossings.  An edit deletes both
% passages of each crossing in del/3 and inserts the passages of ins/6; a swap keeps
% the length.
n_after(t,O,(M - 2*D + I) / 2) :- op(t,O,_,_), len(t,M),
    D = #count{ C : del(t,O,C) }, I = #count{ K,R : ins(t,O,K,R,_,_) }.

% keep(t,O): the result of O lies in the window
keep(t,O) :- n_after(t,O,N), window(t,Lo,Hi), Lo <= N, N <= Hi.

% ---- Display: show.lp's atoms, of the kept operations (and no other atom) ---------
#show.
#show op(t,O,T,K)          : op(t,O,T,K), keep(t,O).
#show del(t,O,C)           : del(t,O,C), keep(t,O).
#show swap(t,O,K)          : swap(t,O,K), keep(t,O).
#show ins(t,O,K,R,X,L)     : ins(t,O,K,R,X,L), keep(t,O).
#show new_sign(t,O,X,G)    : new_sign(t,O,X,G), keep(t,O).

#program name(t).
#show label(t,O,N)         : label(t,O,N), keep(t,O).

#program region(t).
#show region(t,O,R,K)      : region(t,O,R,K), keep(t,O).
