% options.lp -- the grasp sets that can perform each operation (paper section 4).
%
% An operation is performed by one manipulator grasping one segment of its crossing
% region and moving it by a unit motion, or by two moving together
% (realizability_pair/9).  This file turns the realizability table (written for a
% reference case, see realizability.lp) into the grasp sets of each operation of the
% state at t.
%
% Input, from each operation file's region(t) part:
%   region(t,O,R,K)    segment K is in O's crossing region in role R
%   ref_sign(t,O,G)    the type of O's own crossing (types I and IV), by which the
%                      table is mirrored
%   reversed(t,O)      O works at E_l, while the table is written for E_r
% Any segment may be grasped, the one next to a fixture too: a fixed end is never
% moved because no operation moves it (RO_IV and CO_IV need a free end) and the knot
% file may not list it as grasped.  An operation whose type has no entries in the
% table is not graded: a plan may still use it, with no grasp ("no grasp data").

#program region(t).

% ---- Define: the table's directions, turned for O --------------------------------
% turned(t,O,M,Why): for O, the table's direction of motion M is reversed, because
% O's crossing has type "-" (Why = mirror; rotations are helix handedness), or O
% works at E_l (Why = reverse; directions along the central axis)
turned(t,O,M,mirror)  :- ref_sign(t,O,"-"), rotation(M).
turned(t,O,M,reverse) :- reversed(t,O), along_axis(M).
% turns(t,O,M): for O, motion M goes the other way from the table (turned once; turned
% twice, it is back)
turns(t,O,M) :- turned(t,O,M,_), #count{ W : turned(t,O,M,W) } = 1.

% ---- Define: the grasp sets ------------------------------------------------------
% can(t,O,K,M,D,V): one manipulator grasping segment K and moving it by M,D performs
% O with realizability V > 0 (in some role of K in O's region)
can(t,O,K,M,D,V)  :- region(t,O,R,K), op(t,O,Ty,Ki),
                     realizability(Ty,Ki,R,M,D,V), V > 0, not turns(t,O,M).
can(t,O,K,M,D2,V) :- region(t,O,R,K), op(t,O,Ty,Ki),
                     realizability(Ty,Ki,R,M,D,V), V > 0, turns(t,O,M), opposite(D,D2).

% grasp_option(t,O,S,V): grasp set S performs O with realizability V (the best over
% the roles its segments have), where S is
%   one(K,M,D)               one manipulator on segment K, moving by M,D
%   two(K1,M1,D1,K2,M2,D2)   two manipulators, on K1 and K2 (K1 != K2), together
% grasp_of(t,O,S,K,M,D): set S grasps segment K and moves it by M,D
grasp_option(t,O,one(K,M,D),V) :- can(t,O,K,M,D,_), V = #max{ X : can(t,O,K,M,D,X) }.
grasp_of(t,O,one(K,M,D),K,M,D) :- grasp_option(t,O,one(K,M,D),_).

% as_turned(t,O,M,D,D2): for O, the table's motion M,D is M,D2 (for pairs)
as_turned(t,O,M,D,D)  :- op(t,O,Ty,Ki), realizability_pair(Ty,Ki,_,_,_,_,_,_,_), motion(M,D),
                         not turns(t,O,M).
as_turned(t,O,M,D,D2) :- turns(t,O,M), motion(M,D), opposite(D,D2).
can_pair(t,O,two(K1,M1,E1,K2,M2,E2),V) :-
    op(t,O,Ty,Ki), realizability_pair(Ty,Ki,R1,M1,D1,R2,M2,D2,V), V > 0,
    region(t,O,R1,K1), region(t,O,R2,K2), K1 != K2,
    as_turned(t,O,M1,D1,E1), as_turned(t,O,M2,D2,E2).
grasp_option(t,O,S,V) :- can_pair(t,O,S,_), V = #max{ X : can_pair(t,O,S,X) }.
grasp_of(t,O,S,K1,M1,D1; t,O,S,K2,M2,D2) :- can_pair(t,O,S,_), S = two(K1,M1,D1,K2,M2,D2).

% graded(t,O): O's type and kind are in the table, so a plan performs O by one of its
% grasp sets (with none, O cannot be performed)
graded(t,O) :- op(t,O,Ty,Ki), realizability(Ty,Ki,_,_,_,_).
