% two_loops.lp -- the tutorial's extension: RO_I2, pulling out two loops that follow
% each other along the rope, in one operation (docs/tutorial.md, "6. Adding an operation type").
%
% Precondition: the two passages of crossing C are adjacent (a loop, as for RO_I),
% and so are those of crossing D, right after them: positions P, P+1 and P+2, P+3.
% Effect: delete C and D.  The type is "I2", the kind raveling; without a name(t)
% rule the operation is printed as its term, RO_I2(Ci,Cj), C before D along the rope.

#program step(t).

% two_loops(t,C,D,P): the loop of C at positions P, P+1 is followed by the loop of D
two_loops(t,C,D,P) :- at(t,P,C,_), at(t,P+1,C,_), at(t,P+2,D,_), at(t,P+3,D,_), C != D.

op(t,ro_i2(C,D),"I2",raveling) :- two_loops(t,C,D,_).
del(t,ro_i2(C,D),(C;D))        :- op(t,ro_i2(C,D),"I2",raveling).
