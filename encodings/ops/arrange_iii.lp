% arrange_iii.lp -- AO_III, the type-III arranging operation (Reidemeister III, Fig. 4(c)).
%
% Precondition: three segments bound one triangular face, each joining two of the
% crossings Ci, Cj, Ck; one segment is above at both its ends and one is below at
% both (the third passes between them).  The middle strand can then be slid across
% the crossing of the other two.
% Effect: on each of the three segments the two passages swap places; every crossing
% keeps its type and its layers.  AO_III is its own inverse.

#program step(t).

% triangle(t,K1,K2,K3): segments K1 < K2, K3 are the sides of a face of three, in order
triangle(t,K1,K2,K3) :- next(t,d(K1,X),d(K2,Y)), next(t,d(K2,Y),d(K3,Z)),
                        next(t,d(K3,Z),d(K1,X)), K1 < K2, K1 < K3, K2 != K3,
                        joins(t,K1,_,_), joins(t,K2,_,_), joins(t,K3,_,_).

% tri_cross(t,K1,K2,K3,C): C is a crossing at a corner of that triangle
tri_cross(t,K1,K2,K3,C) :- triangle(t,K1,K2,K3), at(t,X,C,_), X = (K1;K2;K3).
tri_cross(t,K1,K2,K3,C) :- triangle(t,K1,K2,K3), at(t,X+1,C,_), X = (K1;K2;K3).

% tri_ok(t,K1,K2,K3): the triangle has three corners and the layer pattern of RO_III
tri_ok(t,K1,K2,K3) :- triangle(t,K1,K2,K3), #count{ C : tri_cross(t,K1,K2,K3,C) } = 3,
    1 { above_both(t,K1); above_both(t,K2); above_both(t,K3) },
    1 { below_both(t,K1); below_both(t,K2); below_both(t,K3) }.

% the operation is known by its segments; it is named by its crossings (below)
op(t,ao_iii(K1,K2,K3),"III",arranging) :- tri_ok(t,K1,K2,K3).

% swap(t,O,K): O swaps the passages at positions K and K+1
swap(t,ao_iii(K1,K2,K3),(K1;K2;K3)) :- tri_ok(t,K1,K2,K3).

#program name(t).

% label(t,O,N): O is written N in output, here AO_III(Ci,Cj,Ck) with i < j < k
label(t,ao_iii(K1,K2,K3),ao_iii(I,J,K)) :- tri_ok(t,K1,K2,K3),
    I = #min{ C : tri_cross(t,K1,K2,K3,C) }, K = #max{ C : tri_cross(t,K1,K2,K3,C) },
    tri_cross(t,K1,K2,K3,J), J != I, J != K.
