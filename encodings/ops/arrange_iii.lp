% arrange_iii.lp -- AO_III, the type-III arranging operation (Reidemeister III, Fig. 4(c)).
%
% Precondition: three segments bound one triangular face, each joining two of the
% crossings Ci, Cj, Ck; one segment is above at both its ends and one is below at
% both (the third passes between them).  The middle strand can then be slid across
% the crossing of the other two.
% Effect: on each of the three segments the two passages swap places; every crossing
% keeps its type and its layers.  AO_III is its own inverse.

#program step(t).

% triangle(t,K1,K2,K3): segments K1 < K2, K3 are the sides of a face of three sides.
% None is a tail: a face along a tail has it twice (see bigon/3 in ravel_ii.lp).
triangle(t,K1,K2,K3) :- next(t,d(K1,X1),d(K2,X2)), next(t,d(K2,X2),d(K3,X3)),
    next(t,d(K3,X3),d(K1,X1)), K1 < K2, K1 < K3, K2 != K3.

% tri_ok(t,K1,K2,K3): three corners at three crossings, and the layer pattern of RO_III.
% Each pair of corners are the two ends of one side, so the corners are three
% different crossings exactly when no side is a loop.
% has_top / has_bottom(t,K1,K2,K3): a side of the triangle is above / below at both ends
tri_ok(t,K1,K2,K3) :- triangle(t,K1,K2,K3), not loop(t,K1), not loop(t,K2), not loop(t,K3),
    has_top(t,K1,K2,K3), has_bottom(t,K1,K2,K3).
has_top(t,K1,K2,K3)    :- triangle(t,K1,K2,K3), above_both(t,(K1;K2;K3)).
has_bottom(t,K1,K2,K3) :- triangle(t,K1,K2,K3), below_both(t,(K1;K2;K3)).

% the operation is known by its segments; it is named by its crossings (below)
op(t,ao_iii(K1,K2,K3),"III",arranging) :- tri_ok(t,K1,K2,K3).

% swap(t,O,K): O swaps the passages at positions K and K+1
swap(t,ao_iii(K1,K2,K3),(K1;K2;K3)) :- tri_ok(t,K1,K2,K3).

#program region(t).

% the three sides: top (above at both ends), bottom (below at both), middle
region(t,ao_iii(K1,K2,K3),top,K)    :- tri_ok(t,K1,K2,K3), K = (K1;K2;K3), above_both(t,K).
region(t,ao_iii(K1,K2,K3),bottom,K) :- tri_ok(t,K1,K2,K3), K = (K1;K2;K3), below_both(t,K).
region(t,ao_iii(K1,K2,K3),middle,K) :- tri_ok(t,K1,K2,K3), K = (K1;K2;K3),
    not above_both(t,K), not below_both(t,K).

#program name(t).

% label(t,O,N): O is written N in output, here AO_III(Ci,Cj,Ck) with i < j < k.
% Side K1 joins corners A and B; the third corner C is the end of side K2 that is
% neither.  The three are sorted by arithmetic (min(X,Y) = (X+Y-|X-Y|)/2, max with
% +|X-Y|), which grounds faster than #min and #max aggregates.
label(t,ao_iii(K1,K2,K3),ao_iii(I,J,K)) :- tri_ok(t,K1,K2,K3),
    at(t,K1,A,_), at(t,K1+1,B,_), at(t,(K2;K2+1),C,_), C != A, C != B,
    Lo = (A+B-|A-B|)/2, Hi = (A+B+|A-B|)/2,
    I = (Lo+C-|Lo-C|)/2, K = (Hi+C+|Hi-C|)/2, J = A+B+C-I-K.
