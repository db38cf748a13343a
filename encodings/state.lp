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

#program step(t).

% ---- Define: positions, segments, the two passages of a crossing -------------------

% end(t,P,E): position P is the end E (left = E_l, right = E_r)
end(t,0,left) :- len(t,_).
end(t,M+1,right) :- len(t,M).

% cross(t,P): position P is a passage through a crossing (not an end)
cross(t,P) :- at(t,P,_,_).

% seg(t,K): segment K joins positions K and K+1; the paper names it L_{x,y}
seg(t,0..M) :- len(t,M).

% mate(t,P,Q): P and Q are the two passages of one crossing
mate(t,P,Q) :- at(t,P,C,_), at(t,Q,C,_), P != Q.

% over(t,P) / under(t,P): the passage at P is above / below the other one
over(t,P)  :- at(t,P,_,a).
under(t,P) :- at(t,P,_,b).

% ksign(t,C,S): the knot-theory sign S (+1 / -1) of crossing C.  The paper's "+" is
% the left-hand helix crossing, sign -1 (README, "Sign convention").
ksign(t,C,-1) :- sign(t,C,"+").
ksign(t,C, 1) :- sign(t,C,"-").

% ---- Define: the rotation system --------------------------------------------------
% An arm is arm(P,in) (the end of segment P-1 at position P) or arm(P,out) (the start
% of segment P at position P).  ccw(t,A,B): around its crossing, arm B follows arm A
% counter-clockwise.  For over passage O and under passage U the order is
%   sign +1:  (O,out) (U,out) (O,in) (U,in)
%   sign -1:  (O,out) (U,in)  (O,in) (U,out)

ccw4(t,O,U, arm(O,out),arm(U,out),arm(O,in),arm(U,in)) :-
    over(t,O), mate(t,O,U), at(t,O,C,_), ksign(t,C,1).
ccw4(t,O,U, arm(O,out),arm(U,in),arm(O,in),arm(U,out)) :-
    over(t,O), mate(t,O,U), at(t,O,C,_), ksign(t,C,-1).
ccw(t,A,B) :- ccw4(t,_,_,A,B,_,_).
ccw(t,B,C) :- ccw4(t,_,_,_,B,C,_).
ccw(t,C,D) :- ccw4(t,_,_,_,_,C,D).
ccw(t,D,A) :- ccw4(t,_,_,A,_,_,D).

% ---- Define: darts and faces ------------------------------------------------------
% dart(t,d(K,f)) walks segment K forward (from P=K to K+1), d(K,b) backward.
% next(t,D,E): E follows D on the boundary of the face on D's left.  Arriving at a
% crossing by arm A, the face continues by the arm clockwise after A; at an end it
% turns back along the same segment.

dart(t,d(K,f)) :- seg(t,K).
dart(t,d(K,b)) :- seg(t,K).

% arrives(t,D,A): dart D arrives at arm A;  leaves(t,A,D): leaving by arm A is dart D
arrives(t,d(K,f),arm(K+1,in)) :- seg(t,K).
arrives(t,d(K,b),arm(K,out))  :- seg(t,K).
leaves(t,arm(P,out),d(P,f)) :- seg(t,P).
leaves(t,arm(P,in),d(P-1,b)) :- seg(t,P-1), P > 0.

next(t,D,E) :- arrives(t,D,A), ccw(t,B,A), leaves(t,B,E).
next(t,D,E) :- arrives(t,D,arm(P,X)), end(t,P,_), leaves(t,arm(P,X),E).

% joins(t,K,P,Q): segment K joins the passages at P = K and Q = K+1, both crossings
joins(t,K,K,K+1) :- seg(t,K), cross(t,K), cross(t,K+1).

% above_both(t,K) / below_both(t,K): segment K is above (below) at both its crossings
above_both(t,K) :- joins(t,K,P,Q), over(t,P), over(t,Q).
below_both(t,K) :- joins(t,K,P,Q), under(t,P), under(t,Q).

% flip(L,L2): the other layer;  ptype(S,G): knot sign S is the paper's type G
flip(a,b).  flip(b,a).
ptype(1,"-").  ptype(-1,"+").
% lsign(L,S): layer a counts +1, b counts -1;  dsign(X,S): a dart forward +1, backward -1
lsign(a,1).  lsign(b,-1).
dsign(f,1).  dsign(b,-1).
