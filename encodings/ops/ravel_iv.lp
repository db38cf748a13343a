% ravel_iv.lp -- RO_IV, the type-IV raveling operation (the endpoint move, Fig. 4(d)).
%
% Precondition: a passage of crossing C is next to an end that is not fixed: the end
% can be pulled back through C.  Effect: delete C.

#program step(t).

% tail(t,C): a passage of C is next to a free end
tail(t,C) :- at(t,1,C,_), not fixed(left).
tail(t,C) :- at(t,M,C,_), len(t,M), not fixed(right).

op(t,ro_iv(C),"IV",raveling) :- tail(t,C).
del(t,ro_iv(C),C)            :- tail(t,C).
