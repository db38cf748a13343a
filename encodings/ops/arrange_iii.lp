% arrange_iii.lp -- AO_III, the type-III arranging operation (Reidemeister III, Fig. 4(c)).
%
% Precondition: three segments bound one triangular face, each joining two of the
% crossings Ci, Cj, Ck; one segment is above at both its ends and one is below at
% both (the third passes between them).  The middle strand can then be slid across
% the crossing of the other two.
% Effect: on each of the three segments the two passages swap places; every crossing
% keeps its type and its layers.  AO_III is its own inverse.

#program step(t).

% triangle(t,K1,X1,K2,X2,K3,X3): the darts d(K1,X1), d(K2,X2), d(K3,X3) go round a face
% of three sides, K1 < K2, K3 (each face is found once)
triangle(t,K1,X1,K2,X2,K3,X3) :- next(t,d(K1,X1),d(K2,X2)), next(t,d(K2,X2),d(K3,X3)),
    next(t,d(K3,X3),d(K1,X1)), K1 < K2, K1 < K3, K2 != K3,
    joins(t,K1,_,_), joins(t,K2,_,_), joins(t,K3,_,_).

% corner(t,K1,K2,K3,P): the face turns at the crossing of position P, where one of its
% darts arrives (d(K,f) arrives at K+1, d(K,b) at K)
arrives(f,1).  arrives(b,0).
corner(t,K1,K2,K3,K+H) :- triangle(t,K1,X1,K2,X2,K3,X3), (K,X) = ((K1,X1);(K2,X2);(K3,X3)),
    arrives(X,H).

% shared(t,K1,K2,K3): two corners of the face are one crossing (it is not a triangle
% of three crossings); a corner is met through either passage of its crossing
shared(t,K1,K2,K3) :- corner(t,K1,K2,K3,P), corner(t,K1,K2,K3,Q), partner(t,P,Q).
shared(t,K1,K2,K3) :- triangle(t,K1,_,K2,_,K3,_), #count{ P : corner(t,K1,K2,K3,P) } < 3.

% tri_ok(t,K1,K2,K3): three corners, three crossings, and the layer pattern of RO_III
tri_ok(t,K1,K2,K3) :- triangle(t,K1,_,K2,_,K3,_), not shared(t,K1,K2,K3),
    1 { above_both(t,K1); above_both(t,K2); above_both(t,K3) },
    1 { below_both(t,K1); below_both(t,K2); below_both(t,K3) }.

% the operation is known by its segments; it is named by its crossings (below)
op(t,ao_iii(K1,K2,K3),"III",arranging) :- tri_ok(t,K1,K2,K3).

% swap(t,O,K): O swaps the passages at positions K and K+1
swap(t,ao_iii(K1,K2,K3),(K1;K2;K3)) :- tri_ok(t,K1,K2,K3).

#program name(t).

% tri_cross(t,K1,K2,K3,C): C is a crossing at a corner of the triangle
tri_cross(t,K1,K2,K3,C) :- tri_ok(t,K1,K2,K3), at(t,X,C,_), X = (K1;K2;K3).
tri_cross(t,K1,K2,K3,C) :- tri_ok(t,K1,K2,K3), at(t,X+1,C,_), X = (K1;K2;K3).

% label(t,O,N): O is written N in output, here AO_III(Ci,Cj,Ck) with i < j < k
label(t,ao_iii(K1,K2,K3),ao_iii(I,J,K)) :- tri_ok(t,K1,K2,K3),
    I = #min{ C : tri_cross(t,K1,K2,K3,C) }, K = #max{ C : tri_cross(t,K1,K2,K3,C) },
    tri_cross(t,K1,K2,K3,J), J != I, J != K.
