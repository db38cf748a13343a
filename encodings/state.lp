% state.lp -- the crossing state at step t and what the operations need to know of it.
%
% Every operation file is written for "the state at step t" (#program step(t)).
% knotasp grounds step(t) once per state: for a network, t is a state's number;
% for planning, t is a time step.  docs/model.md sections 1 and 2.
%
% ---------------------------------------------------------------------------------
% Input (facts given by knotasp, or derived by plan/effects.lp for a later step)
%   crossing(t,C,O,U,G)  crossing C has the paper's type G ("+", the left-hand helix,
%                   or "-"); the rope passes it above at position O and below at
%                   position U of the walk from E_l (positions 1..M).  Given for
%                   the states of a network and the first state of a plan.
%   len(t,M)        the walk has M = 2n passages; E_l is position 0, E_r is M+1
%   fixed(E)        end E (left or right) is held by a fixture (the same at every t)
% One fact per crossing rather than one per passage: a state of n crossings is n+1
% facts, and reading facts is a good part of what clingo spends on a large network.
% ---------------------------------------------------------------------------------

% Program parts (every encoding file uses these names):
%   state(t)  at/4, sign/3 and cross/4 below, the passages of the state at t (grounded
%             as soon as the state at t exists; for a plan, before the operations on it)
%   step(t)   the state at t and the operations that apply to it: op(t,O,Type,Kind)
%             and its effect (ops/*.lp, introduced in ops/ravel_i.lp)
%   name(t)   label(t,O,N): operation O of the state at t is printed N, e.g.
%             ao_iii(1,2,3) for AO_III(C1,C2,C3); new(I) stands for the I-th new
%             crossing, named by its number in the result.  Optional: without a
%             label, O itself is printed.  knotasp grounds name(t) only for output,
%             so a plan search never pays for names.
%   region(t) region(t,O,R,K): segment K of the state at t belongs to the crossing
%             region of operation O, in role R (paper section 4: the segments a
%             manipulator may grasp to perform O); e.g. RO_I's before, loop, after.
%             Two more facts there say how the realizability table (grasp/) applies:
%             ref_sign(t,O,G): O's own crossing has type G (types I and IV), and
%             reversed(t,O): O works at E_l (the table is written for E_r).
%             grasp/options.lp turns these into O's grasp sets.  Grounded for the
%             steps of a plan.
%   options(t) the grasp sets of the operation chosen at t (grasp/options.lp)
%   grasps(t) the grasps of transition t-1 -> t (plan/grasps.lp, plan/criteria.lp)
% ---------------------------------------------------------------------------------

#program state(t).

% ---- Define: passages and layers ------------------------------------------------

% at(t,P,C,L): position P of the walk is a passage through crossing C with layer L,
% a (above) or b (below).  sign(t,C,G): crossing C has type G.  cross(t,O,U,G): the
% over passage at O and the under passage at U make a crossing of type G (its
% positions, whichever crossing it is).  For a step of a plan after the first,
% plan/effects.lp derives these three from the edit instead (crossing/5 itself would
% have to be derived for every crossing number and pair of positions).
at(t,O,C,a)      :- crossing(t,C,O,_,_).
at(t,U,C,b)      :- crossing(t,C,_,U,_).
sign(t,C,G)      :- crossing(t,C,_,_,G).
cross(t,O,U,G)   :- crossing(t,_,O,U,G).

#program step(t).

% Segment K joins positions K and K+1 (0 is E_l, M+1 is E_r); the paper names it
% L_{x,y}.  Segments 1..M-1 join two passages; 0 and M are the tails at the ends.

% loop(t,K): segment K joins the two passages of one crossing (a loop)
loop(t,K) :- at(t,K,C,_), at(t,K+1,C,_).

% above_both(t,K) / below_both(t,K): segment K is above (below) at both its crossings
above_both(t,K) :- at(t,K,_,a), at(t,K+1,_,a).
below_both(t,K) :- at(t,K,_,b), at(t,K+1,_,b).

% ---- Define: faces, from the rotation at each crossing -----------------------------
% A dart walks a segment: d(K,f) forward (from position K to K+1), d(K,b) backward.
% From position P the rope leaves its crossing forward by d(P,f) and backward by
% d(P-1,b).  Counter-clockwise around a crossing, with O the over passage and U the
% under passage, the four leaving darts are (the rotation system of the diagram):
%   knot sign +1 (paper's "-"):  d(O,f), d(U,f), d(O-1,b), d(U-1,b)
%   knot sign -1 (paper's "+"):  d(O,f), d(U-1,b), d(O-1,b), d(U,f)
% (README, "Sign convention": the paper's "+" is the left-hand helix, sign -1.)
%
% next(t,D,E): E follows D on the boundary of the face on D's left.  D arrives at a
% crossing where its reverse R leaves; the face goes on by the leaving dart E just
% before R in the counter-clockwise order (that is, just clockwise of R).  So each
% consecutive pair "E, R" of a rotation above gives next(reverse of R, E): four per
% crossing.  At an end the face turns back along the same segment.
% (Faces are orbits of next/3; faces.lp builds them whole where they are needed.
% The operations here need only bigons and triangles, which next/3 tells locally.)

next(t,d(U,b),d(O,f))     :- cross(t,O,U,"-").   % d(O,f) before d(U,f)
next(t,d(O-1,f),d(U,f))   :- cross(t,O,U,"-").   % d(U,f) before d(O-1,b)
next(t,d(U-1,f),d(O-1,b)) :- cross(t,O,U,"-").   % d(O-1,b) before d(U-1,b)
next(t,d(O,b),d(U-1,b))   :- cross(t,O,U,"-").   % d(U-1,b) before d(O,f)
next(t,d(U-1,f),d(O,f))   :- cross(t,O,U,"+").   % d(O,f) before d(U-1,b)
next(t,d(O-1,f),d(U-1,b)) :- cross(t,O,U,"+").   % d(U-1,b) before d(O-1,b)
next(t,d(U,b),d(O-1,b))   :- cross(t,O,U,"+").   % d(O-1,b) before d(U,f)
next(t,d(O,b),d(U,f))     :- cross(t,O,U,"+").   % d(U,f) before d(O,f)
next(t,d(M,f),d(M,b)) :- len(t,M).
next(t,d(0,b),d(0,f)) :- len(t,_).

#program base.

% ---- Define: small helpers (constants, the same at every step) --------------------
% flip(L,L2): the other layer;  ptype(S,G): knot sign S is the paper's type G
flip(a,b).  flip(b,a).
ptype(1,"-").  ptype(-1,"+").
% lsign(L,S): layer a counts +1, b counts -1;  dsign(X,S): a dart forward +1, backward -1
lsign(a,1).  lsign(b,-1).
dsign(f,1).  dsign(b,-1).
