% ravel_i.lp -- RO_I, the type-I raveling operation (Reidemeister I, paper Fig. 4(a)).
%
% Precondition: the two passages of crossing C are adjacent, so the segment between
% them is a loop; a loop bounds a face of its own (a monogon) and can be pulled out.
% Effect: delete C.

#program step(t).

% op(t,O,Type,Kind): operation O applies to the state at step t; Type is the paper's
% type ("I", "II", "III", "IV"), Kind is raveling, arranging or crossing.
% del(t,O,C): O deletes crossing C.
op(t,ro_i(C),"I",raveling) :- at(t,P,C,_), at(t,P+1,C,_).
del(t,ro_i(C),C)           :- op(t,ro_i(C),"I",raveling).

#program region(t).

% the loop K and the segments just before and after it (Fig. 4(a-2): L_{x,ib},
% L_{ib,if}, L_{if,y})
region(t,ro_i(C),before,K-1; t,ro_i(C),loop,K; t,ro_i(C),after,K+1) :-
    op(t,ro_i(C),"I",raveling), at(t,K,C,_), at(t,K+1,C,_).
% the realizability table is mirrored by the type of the loop's crossing
ref_sign(t,ro_i(C),G) :- op(t,ro_i(C),"I",raveling), sign(t,C,G).
