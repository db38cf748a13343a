% ravel_iv.lp -- RO_IV, the type-IV raveling operation (the endpoint move, Fig. 4(d)).
%
% Precondition: a passage of crossing C is next to an end that is not fixed: the end
% can be pulled back through C.  Effect: delete C.

#program step(t).

% tail(t,E,C): a passage of C is next to the free end E
tail(t,left,C)  :- at(t,1,C,_), not fixed(left).
tail(t,right,C) :- at(t,M,C,_), len(t,M), not fixed(right).

% the operation is known by its end and crossing; it is printed RO_IV(C)
op(t,ro_iv(E,C),"IV",raveling) :- tail(t,E,C).
del(t,ro_iv(E,C),C)            :- tail(t,E,C).

#program region(t).

% the tail (from the end to its first crossing) and the segment behind the tail's
% passage (Table 2: L_{3b,r} and L_{2a,3b} for RO_IV(C3))
region(t,ro_iv(left,C),tail,0; t,ro_iv(left,C),behind,1) :- op(t,ro_iv(left,C),"IV",raveling).
region(t,ro_iv(right,C),tail,M; t,ro_iv(right,C),behind,M-1) :-
    op(t,ro_iv(right,C),"IV",raveling), len(t,M).
% the table is mirrored by the type of C, and written for E_r (reversed at E_l)
ref_sign(t,ro_iv(E,C),G) :- op(t,ro_iv(E,C),"IV",raveling), sign(t,C,G).
reversed(t,ro_iv(left,C)) :- op(t,ro_iv(left,C),"IV",raveling).

#program name(t).

label(t,ro_iv(E,C),ro_iv(C)) :- op(t,ro_iv(E,C),"IV",raveling).
