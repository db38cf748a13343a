% state.lp -- the crossing state at step t and what the operations need to know of it.
%
% Every operation file is written for "the state at step t" (#program step(t)).
% knotasp grounds step(t) once per state: for a network, t is a state's number;
% for planning, t is a time step.  MODEL.md sections 1 and 2.
%
% ---------------------------------------------------------------------------------
% Input (facts given by knotasp)
%   at(t,P,C,L)     position P (1..M) of the walk from E_l is a passage through
%                   crossing C with layer L: a (above) or b (below)
%   sign(t,C,G)     crossing C has the paper's type G: "+" (left-hand helix) or "-"
%   len(t,M)        the walk has M = 2n passages; E_l is position 0, E_r is M+1
%   fixed(E)        end E (left or right) is held by a fixture (the same at every t)
% ---------------------------------------------------------------------------------

% Program parts (every encoding file uses these names):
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

#program step(t).

% ---- Define: positions, segments, layers -----------------------------------------

% seg(t,K): segment K joins positions K and K+1; the paper names it L_{x,y}
seg(t,0..M) :- len(t,M).

% joins(t,K,P,Q): segment K joins the passages at P = K and Q = K+1, both crossings
joins(t,K,K,K+1) :- at(t,K,_,_), at(t,K+1,_,_).

% loop(t,K): segment K joins the two passages of one crossing (a loop)
loop(t,K) :- at(t,K,C,_), at(t,K+1,C,_).

% over(t,P) / under(t,P): the passage at P is above / below the other one
over(t,P)  :- at(t,P,_,a).
under(t,P) :- at(t,P,_,b).

% above_both(t,K) / below_both(t,K): segment K is above (below) at both its crossings
above_both(t,K) :- joins(t,K,P,Q), over(t,P), over(t,Q).
below_both(t,K) :- joins(t,K,P,Q), under(t,P), under(t,Q).

% ---- Define: darts and the rotation system ----------------------------------------
% A dart walks a segment: d(K,f) forward (from position K to K+1), d(K,b) backward.
% Around a crossing we order the four darts that leave it: from position P the rope
% leaves forward by d(P,f) and backward by d(P-1,b).
% ccw(t,D,E): around its crossing, the leaving dart E follows D counter-clockwise.
% For the over passage O and the under passage U of a crossing, in that order:
%   knot sign +1 (paper's "-"):  O forward, U forward, O backward, U backward
%   knot sign -1 (paper's "+"):  O forward, U backward, O backward, U forward
% (README, "Sign convention": the paper's "+" is the left-hand helix, sign -1.)

% cross(t,O,U,G): the over passage at O and the under passage at U make a crossing of
% type G (one atom per pair of positions, whichever crossing it is)
cross(t,O,U,G) :- at(t,O,C,a), at(t,U,C,b), sign(t,C,G).

ccw(t,d(O,f),d(U,f))     :- cross(t,O,U,"-").
ccw(t,d(U,f),d(O-1,b))   :- cross(t,O,U,"-").
ccw(t,d(O-1,b),d(U-1,b)) :- cross(t,O,U,"-").
ccw(t,d(U-1,b),d(O,f))   :- cross(t,O,U,"-").
ccw(t,d(O,f),d(U-1,b))   :- cross(t,O,U,"+").
ccw(t,d(U-1,b),d(O-1,b)) :- cross(t,O,U,"+").
ccw(t,d(O-1,b),d(U,f))   :- cross(t,O,U,"+").
ccw(t,d(U,f),d(O,f))     :- cross(t,O,U,"+").

% ---- Define: faces ----------------------------------------------------------------
% next(t,D,E): E follows D on the boundary of the face on D's left.  D arrives at a
% crossing where its reverse leaves; the face goes on by the leaving dart just
% clockwise of that reverse.  At an end the face turns back along the same segment.

next(t,d(K,f),E) :- ccw(t,E,d(K,b)).
next(t,d(K,b),E) :- ccw(t,E,d(K,f)).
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
