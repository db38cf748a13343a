% options.lp -- the grasp sets that can perform the chosen operation (paper section 4).
%
% An operation is performed by one manipulator grasping one segment of its crossing
% region and moving it by a unit motion, or by two moving together
% (realizability_pair/9).  This file turns the realizability table (written for a
% reference case, see realizability.lp) into the grasp sets of the operation chosen
% at step t.
%
% Input:
%   chosen(t,O)        O is the operation performed on the state at t: in a plan,
%                      the one done (plan/grasps.lp); for one operation, given
%   region(t,O,R,K)    segment K is in O's crossing region in role R
%   ref_sign(t,O,G)    the type of O's own crossing (types I and IV), by which the
%                      table is mirrored
%   reversed(t,O)      O works at E_l, while the table is written for E_r
% (the last three from each operation file's region(t) part).  Everything below
% depends on the chosen operation only through role/3, chosen_type/3 and turned/3, so
% a plan grounds it once per step, not once per operation.
%
% Any segment may be grasped, the one next to a fixture too: a fixed end is never
% moved because no operation moves it (RO_IV and CO_IV need a free end) and the knot
% file may not list it as grasped.  An operation whose type has no entries in the
% table is not graded: a plan may still use it, with no grasp ("no grasp data").

#program options(t).

% ---- Define: the chosen operation, as the table sees it ---------------------------
% role(t,K,R): segment K has role R in the chosen operation's crossing region
role(t,K,R) :- chosen(t,O), region(t,O,R,K).
% chosen_type(t,Ty,Ki): the chosen operation has type Ty and kind Ki
chosen_type(t,Ty,Ki) :- chosen(t,O), op(t,O,Ty,Ki).
% graded(t): the table has entries for that type and kind, so the operation is
% performed by one of its grasp sets (with none, it cannot be performed)
graded(t) :- chosen_type(t,Ty,Ki), realizability(Ty,Ki,_,_,_,_).

% turned(t,M,Why): the table's direction of motion M is reversed, because the
% operation's crossing has type "-" (Why = mirror; rotations are helix handedness),
% or it works at E_l (Why = reverse; directions along the central axis)
turned(t,M,mirror)  :- chosen(t,O), ref_sign(t,O,"-"), rotation(M).
turned(t,M,reverse) :- chosen(t,O), reversed(t,O), along_axis(M).
% turns(t,M): motion M goes the other way from the table (turned once; turned twice,
% it is back).  as_table(t,M,D,D2): the table's motion M,D is M,D2 here.
turns(t,M) :- turned(t,M,_), #count{ W : turned(t,M,W) } = 1.
as_table(t,M,D,D)  :- chosen(t,_), motion(M,D), not turns(t,M).
as_table(t,M,D,D2) :- turns(t,M), motion(M,D), opposite(D,D2).

% ---- Define: the grasp sets ------------------------------------------------------
% can(t,S,V): grasp set S performs the chosen operation with realizability V > 0
% (in some role of its segments), where S is
%   one(K,M,D)               one manipulator on segment K, moving it by M,D
%   two(K1,M1,D1,K2,M2,D2)   two manipulators, on K1 and K2 (K1 != K2), together
can(t,one(K,M,D2),V) :- role(t,K,R), chosen_type(t,Ty,Ki),
                        realizability(Ty,Ki,R,M,D,V), V > 0, as_table(t,M,D,D2).
can(t,two(K1,M1,E1,K2,M2,E2),V) :-
    chosen_type(t,Ty,Ki), realizability_pair(Ty,Ki,R1,M1,D1,R2,M2,D2,V), V > 0,
    role(t,K1,R1), role(t,K2,R2), K1 != K2, as_table(t,M1,D1,E1), as_table(t,M2,D2,E2).

% option(t,S,V): S is a grasp set of the chosen operation, V its realizability (the
% best, when its segments have several roles)
option(t,S,V) :- can(t,S,V), not can_better(t,S,V).
can_better(t,S,V) :- can(t,S,V), can(t,S,V2), V2 > V.

% ---- Display: which table entry each grasp set comes from -------------------------
% (a part of its own, entries(t), which only knotasp calibrate grounds: a plan's
% program stays as it is without it)
#program entries(t).

% entry(t,S,E,V): grasp set S is the table's entry E, of value V, turned as above,
% where E is
%   one(Ty,Ki,R,M,D)                  realizability(Ty,Ki,R,M,D,V)
%   two(Ty,Ki,R1,M1,D1,R2,M2,D2)      realizability_pair(Ty,Ki,R1,M1,D1,R2,M2,D2,V)
% for every entry, those of value 0 too: what a measured table (knotasp calibrate)
% tallies, by the entry a motion of the rope tried (a set whose segment has two roles
% is two entries; the one of the higher value is the set's option above).
entry(t,one(K,M,D2),one(Ty,Ki,R,M,D),V) :-
    role(t,K,R), chosen_type(t,Ty,Ki), realizability(Ty,Ki,R,M,D,V), as_table(t,M,D,D2).
entry(t,two(K1,M1,E1,K2,M2,E2),two(Ty,Ki,R1,M1,D1,R2,M2,D2),V) :-
    chosen_type(t,Ty,Ki), realizability_pair(Ty,Ki,R1,M1,D1,R2,M2,D2,V),
    role(t,K1,R1), role(t,K2,R2), K1 != K2, as_table(t,M1,D1,E1), as_table(t,M2,D2,E2).
