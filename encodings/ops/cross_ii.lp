% cross_ii.lp -- CO_II, the type-II crossing operation: the inverse of RO_II.
%
% Two segment sides D1, D2 on the boundary of one face: a finger of one is pushed
% across the other through that face, making a bigon with two new crossings P, Q.
% D1's strand is above at both.  Walking D1 the finger is met as P then Q; walking D2,
% as Q then P.  With s1, s2 = +1 for a forward side and -1 for a backward one, the
% knot signs are s1*s2 at P and -s1*s2 at Q (an RO_II pair always has opposite signs).
% When D1 and D2 are the two sides of one segment, the two pairs can stand on it in
% either order (V = 1: D1's pair first along the rope, V = 2: D2's first).  When D1 and
% D2 are the same side, one part of the segment folds over a later part (V = 1: the
% part met first along the side is above, V = 2: the other one).
% Effect: four passages inserted; RO_II(P,Q) takes the result back.

#program step(t).

% pair2(t,D1,D2,V): D1 above D2, both in one face, as variant V
pair2(t,d(K1,X1),d(K2,X2),1) :- inface(t,d(K1,X1),d(K2,X2)), K1 != K2.
pair2(t,d(K,X1),d(K,X2),(1;2)) :- inface(t,d(K,X1),d(K,X2)), X1 != X2.
pair2(t,D,D,(1;2)) :- dart(t,D).

op(t,co_ii(K1,X1,K2,X2,V),"II",crossing) :- pair2(t,d(K1,X1),d(K2,X2),V).

% -- two different sides: dart order P,Q on D1 and Q,P on D2 --------------------------
% rank(X,First,Second,R1,R2): on a side walked forward the first in dart order comes
% first along the rope; on a backward side it comes second
rank(f,1,2). rank(b,2,1).

new_sign(t,co_ii(K1,X1,K2,X2,V),new(1),G) :- pair2(t,d(K1,X1),d(K2,X2),V), (K1,X1) != (K2,X2),
    dsign(X1,S1), dsign(X2,S2), ptype(S1*S2,G).
new_sign(t,co_ii(K1,X1,K2,X2,V),new(2),G) :- pair2(t,d(K1,X1),d(K2,X2),V), (K1,X1) != (K2,X2),
    dsign(X1,S1), dsign(X2,S2), ptype(-S1*S2,G).

% different segments
ins(t,co_ii(K1,X1,K2,X2,1),K1,R1,new(1),a) :- pair2(t,d(K1,X1),d(K2,X2),1), K1 != K2, rank(X1,R1,_).
ins(t,co_ii(K1,X1,K2,X2,1),K1,R2,new(2),a) :- pair2(t,d(K1,X1),d(K2,X2),1), K1 != K2, rank(X1,_,R2).
ins(t,co_ii(K1,X1,K2,X2,1),K2,R1,new(2),b) :- pair2(t,d(K1,X1),d(K2,X2),1), K1 != K2, rank(X2,R1,_).
ins(t,co_ii(K1,X1,K2,X2,1),K2,R2,new(1),b) :- pair2(t,d(K1,X1),d(K2,X2),1), K1 != K2, rank(X2,_,R2).
% the two sides of one segment: D1's pair at ranks 1,2 (V=1) or 3,4 (V=2)
ins(t,co_ii(K,X1,K,X2,V),K,R1+O1,new(1),a) :- pair2(t,d(K,X1),d(K,X2),V), X1 != X2,
    rank(X1,R1,_), O1 = 2*(V-1).
ins(t,co_ii(K,X1,K,X2,V),K,R2+O1,new(2),a) :- pair2(t,d(K,X1),d(K,X2),V), X1 != X2,
    rank(X1,_,R2), O1 = 2*(V-1).
ins(t,co_ii(K,X1,K,X2,V),K,R1+O2,new(2),b) :- pair2(t,d(K,X1),d(K,X2),V), X1 != X2,
    rank(X2,R1,_), O2 = 2*(2-V).
ins(t,co_ii(K,X1,K,X2,V),K,R2+O2,new(1),b) :- pair2(t,d(K,X1),d(K,X2),V), X1 != X2,
    rank(X2,_,R2), O2 = 2*(2-V).

% -- one side folded over itself ------------------------------------------------------
% In dart order the first part meets Q, P and the second part P, Q (Q P P Q); V = 1:
% the first part is above.  Signs: +1 at P and -1 at Q when the second part is above.
fold_sign(1,new(1),-1). fold_sign(1,new(2),1). fold_sign(2,new(1),1). fold_sign(2,new(2),-1).
new_sign(t,co_ii(K,X,K,X,V),Y,G) :- pair2(t,d(K,X),d(K,X),V), fold_sign(V,Y,S), ptype(S,G).
% dart order: (Q,first) (P,first) (P,second) (Q,second); reversed along the rope if X = b
fold(1,new(2),first). fold(2,new(1),first). fold(3,new(1),second). fold(4,new(2),second).
fold_layer(1,first,a). fold_layer(1,second,b). fold_layer(2,first,b). fold_layer(2,second,a).
ins(t,co_ii(K,f,K,f,V),K,R,Y,L) :- pair2(t,d(K,f),d(K,f),V), fold(R,Y,W), fold_layer(V,W,L).
ins(t,co_ii(K,b,K,b,V),K,5-R,Y,L) :- pair2(t,d(K,b),d(K,b),V), fold(R,Y,W), fold_layer(V,W,L).

#program region(t).

% the segment pushed across (its finger goes over) and the segment it crosses
region(t,O,over,K1; t,O,under,K2) :- op(t,O,"II",crossing), O = co_ii(K1,_,K2,_,_).

#program name(t).

% CO_II(P,Q): named by the two new crossings, numbered as in the result
label(t,O,co_ii(new(1),new(2))) :- op(t,O,"II",crossing), O = co_ii(_,_,_,_,_).
