% ravel_ii.lp -- RO_II, the type-II raveling operation (Reidemeister II, Fig. 4(b)).
%
% Precondition: crossings Ci and Cj are joined by two segments that bound one face
% (a bigon), and one of the two segments is above at both Ci and Cj (then the other
% is below at both): one strand lies on top of the other and can be pulled off.
% Effect: delete Ci and Cj.

#program step(t).

% bigon(t,K1,K2): segments K1 < K2 are the two sides of a face with two sides.
% Neither is a tail (segment 0 or M): a tail's two darts follow each other around
% its end (state.lp), so a face along a tail has the tail twice.
bigon(t,K1,K2) :- next(t,d(K1,X),d(K2,Y)), next(t,d(K2,Y),d(K1,X)), K1 < K2.

% the operation is known by its two segments; it is named by its crossings (below)
op(t,ro_ii(K1,K2),"II",raveling) :- bigon(t,K1,K2), not loop(t,K1), above_both(t,K1).
op(t,ro_ii(K1,K2),"II",raveling) :- bigon(t,K1,K2), not loop(t,K1), above_both(t,K2).
% it deletes the two crossings at the ends of its sides
del(t,ro_ii(K1,K2),C) :- op(t,ro_ii(K1,K2),"II",raveling), at(t,(K1;K1+1),C,_).

#program region(t).

% the two sides of the bigon, the upper (above at both crossings) and the lower, and
% the segments on either side of each ("increase the distance between both sides of
% the lower part", paper section 4)
side(t,ro_ii(K1,K2),upper,K1) :- op(t,ro_ii(K1,K2),"II",raveling), above_both(t,K1).
side(t,ro_ii(K1,K2),lower,K2) :- op(t,ro_ii(K1,K2),"II",raveling), above_both(t,K1).
side(t,ro_ii(K1,K2),upper,K2) :- op(t,ro_ii(K1,K2),"II",raveling), not above_both(t,K1).
side(t,ro_ii(K1,K2),lower,K1) :- op(t,ro_ii(K1,K2),"II",raveling), not above_both(t,K1).
region(t,O,S,K) :- side(t,O,S,K).
region(t,O,S_before,K-1) :- side(t,O,S,K), before_name(S,S_before).
region(t,O,S_after,K+1)  :- side(t,O,S,K), after_name(S,S_after).
before_name(upper,upper_before).  before_name(lower,lower_before).
after_name(upper,upper_after).    after_name(lower,lower_after).

#program name(t).

% RO_II(Ci,Cj), i < j
label(t,ro_ii(K1,K2),ro_ii(I,J)) :- op(t,ro_ii(K1,K2),"II",raveling),
    at(t,K1,I,_), at(t,K1+1,J,_), I < J.
label(t,ro_ii(K1,K2),ro_ii(I,J)) :- op(t,ro_ii(K1,K2),"II",raveling),
    at(t,K1,J,_), at(t,K1+1,I,_), I < J.
