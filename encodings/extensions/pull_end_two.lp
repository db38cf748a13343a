% pull_end_two.lp -- an example extension: RO_IV2, pulling a free end back across
% two crossings in one operation (docs/extending.md walks through it).
%
% Load it with:  knotasp network fig2 --encoding pull_end_two.lp
%
% Precondition: the first two passages from a free end belong to two different
% crossings Ci, Cj (the end's tail crosses two strands).
% Effect: delete Ci and Cj.  The type is "IV2", the kind raveling; the operation is
% printed RO_IV2(Ci,Cj), i < j.

#program step(t).

% tail2(t,E,C,D): from the free end E, the tail meets crossing C and then crossing D != C
tail2(t,left,C,D)  :- at(t,1,C,_), at(t,2,D,_), C != D, not fixed(left).
tail2(t,right,C,D) :- len(t,M), at(t,M,C,_), at(t,M-1,D,_), C != D, not fixed(right).

% the operation is known by its end and its two crossings: at E_l and at E_r it is a
% different operation, even when both ends meet the same two crossings
op(t,ro_iv2(E,C,D),"IV2",raveling) :- tail2(t,E,C,D).
del(t,ro_iv2(E,C,D),(C;D))         :- tail2(t,E,C,D).

#program region(t).

% end_seg(t,E,I,K): the I-th segment from end E is segment K (the 0-th is the tail)
end_seg(t,left,I,I)    :- len(t,_), I = 0..2.
end_seg(t,right,I,M-I) :- len(t,M), I = 0..2.
% the tail, the segment between the two crossings it passes, the segment behind the
% second one
iv2_role(0,tail).  iv2_role(1,between).  iv2_role(2,behind).
region(t,ro_iv2(E,C,D),R,K) :- op(t,ro_iv2(E,C,D),"IV2",raveling), iv2_role(I,R),
                               end_seg(t,E,I,K).
% the table (realizability entries below) is written for E_r
reversed(t,ro_iv2(left,C,D)) :- op(t,ro_iv2(left,C,D),"IV2",raveling).

#program name(t).

% RO_IV2(Ci,Cj), i < j: the two crossings sorted by arithmetic (min(C,D) is
% (C+D-|C-D|)/2), which grounds faster than #min and #max aggregates (arrange_iii.lp)
label(t,O,ro_iv2((C+D-|C-D|)/2,(C+D+|C-D|)/2)) :- op(t,O,"IV2",raveling),
                                                  O = ro_iv2(_,C,D).

#program base.

% realizability of RO_IV2 (a missing entry is 0: the combination is excluded)
realizability("IV2",raveling,tail,t_c,"-",100).    % pulling the tail back draws the end out through both crossings
realizability("IV2",raveling,behind,t_c,"-",100).  % pulling the segment behind draws the tail after it
realizability("IV2",raveling,between,t_c,"-",50).  % draws the end out through the first crossing only if the tail follows
