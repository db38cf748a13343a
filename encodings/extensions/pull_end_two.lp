% pull_end_two.lp -- an example extension: RO_IV2, pulling a free end back across
% two crossings in one operation (docs/extending.md walks through it).
%
% Load it with:  knotasp network fig2 --encoding pull_end_two.lp
%
% Precondition: the first two passages from a free end belong to two different
% crossings Ci, Cj (the end's tail crosses two strands).
% Effect: delete Ci and Cj.  The type is "IV2", the kind raveling; the operation is
% printed RO_IV2(Ci,Cj).

#program step(t).

% tail2(t,C,D): from a free end, the tail meets crossing C and then crossing D != C
tail2(t,C,D) :- at(t,1,C,_), at(t,2,D,_), C != D, not fixed(left).
tail2(t,C,D) :- len(t,M), at(t,M,C,_), at(t,M-1,D,_), C != D, not fixed(right).

op(t,ro_iv2(I,J),"IV2",raveling) :- tail2(t,C,D), I = #min{C;D}, J = #max{C;D}.
del(t,ro_iv2(I,J),(I;J))         :- op(t,ro_iv2(I,J),"IV2",raveling).

#program region(t).

% the tail (from the end to its first crossing), the segment between the two
% crossings it passes, and the segment behind the second one
region(t,ro_iv2(I,J),tail,0; t,ro_iv2(I,J),between,1; t,ro_iv2(I,J),behind,2) :-
    op(t,ro_iv2(I,J),"IV2",raveling), at(t,1,C,_), at(t,2,D,_), C != D, not fixed(left),
    I = #min{C;D}, J = #max{C;D}.
region(t,ro_iv2(I,J),tail,M; t,ro_iv2(I,J),between,M-1; t,ro_iv2(I,J),behind,M-2) :-
    op(t,ro_iv2(I,J),"IV2",raveling), len(t,M), at(t,M,C,_), at(t,M-1,D,_), C != D,
    not fixed(right), I = #min{C;D}, J = #max{C;D}.
% the table (grasp/realizability.lp) is written for E_r
reversed(t,ro_iv2(I,J)) :- op(t,ro_iv2(I,J),"IV2",raveling), at(t,1,C,_), at(t,2,D,_),
    C != D, not fixed(left), I = #min{C;D}, J = #max{C;D}.

#program base.

% realizability of RO_IV2 (a missing entry is 0: the combination is excluded)
realizability("IV2",raveling,tail,t_c,"-",100).    % pulling the tail back draws the end out through both crossings
realizability("IV2",raveling,behind,t_c,"-",100).  % pulling the segment behind draws the tail after it
realizability("IV2",raveling,between,t_c,"-",50).  % draws the end out through the first crossing only if the tail follows
