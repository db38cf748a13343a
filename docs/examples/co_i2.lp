% co_i2.lp -- the answer to the tutorial's exercise 4: CO_I2, the inverse of RO_I2
% (two_loops.lp): segment K is twisted into two loops in a row.
%
% As CO_I (encodings/ops/cross_i.lp) does for one loop: the new crossings new(1) and
% new(2) get the type G, and their first passages the layer L.

#program step(t).

op(t,co_i2(K,G,L),"I2",crossing) :- seg(t,K), G = ("+";"-"), flip(L,_).
ins(t,co_i2(K,G,L),K,1,new(1),L)  :- op(t,co_i2(K,G,L),"I2",crossing).
ins(t,co_i2(K,G,L),K,2,new(1),L2) :- op(t,co_i2(K,G,L),"I2",crossing), flip(L,L2).
ins(t,co_i2(K,G,L),K,3,new(2),L)  :- op(t,co_i2(K,G,L),"I2",crossing).
ins(t,co_i2(K,G,L),K,4,new(2),L2) :- op(t,co_i2(K,G,L),"I2",crossing), flip(L,L2).
new_sign(t,co_i2(K,G,L),(new(1);new(2)),G) :- op(t,co_i2(K,G,L),"I2",crossing).

#program name(t).

% CO_I2(X,Y): named by its two new crossings, numbered as in the result
label(t,co_i2(K,G,L),co_i2(new(1),new(2))) :- op(t,co_i2(K,G,L),"I2",crossing).
