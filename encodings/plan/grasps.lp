% grasps.lp -- who holds which piece of rope, and how it moves, at every transition
% (paper sections 4 and 5; docs/model.md sections 5 and 6).
%
% knotasp grounds grasps(t) with region(t-1) (the operation files' crossing regions)
% and options(t-1) (grasp/options.lp) once the horizon has a plan of crossing states,
% so the search for the fewest transitions never pays for grasps.
%
% Input (facts given by knotasp):
%   grasped(K)       a manipulator holds segment K of the initial state (the knot
%                    file's `grasped`: an end is the segment at that end)
%   manipulators(N)  at most N manipulators (--manipulators); no fact, no limit
%
% A manipulator holds a point of the rope, so its grasp stays on the same piece of
% rope while crossings are deleted or added: segments merge (L_{2a,3b} and L_{3b,r}
% become L_{2a,r} when C3 goes) and split (a new crossing on a held segment leaves
% the grasp on one of the pieces; where on the segment the point was taken is not
% part of the state, so the plan may choose).  Two grasps that come onto one piece
% are one grasp from then on.

#program base.

% held(0,K): segment K of the initial state is held
held(0,K) :- grasped(K).

#program grasps(t).

% ---- Generate --------------------------------------------------------------------
% the operation done at t-1 is the one whose grasp sets grasp/options.lp gives
chosen(t-1,O) :- do(t-1,O).

% use(t-1,S): the operation done at t-1 is performed by grasp set S (grasp/options.lp)
1 { use(t-1,S) : option(t-1,S,_) } 1 :- graded(t-1).

% moved_by(t-1,K,M,D): during transition t-1, a manipulator grasps segment K of the
% state at t-1 and moves it by unit motion M,D
moved_by(t-1,K,M,D)    :- use(t-1,one(K,M,D)).
moved_by(t-1,K1,M1,D1) :- use(t-1,two(K1,M1,D1,_,_,_)).
moved_by(t-1,K2,M2,D2) :- use(t-1,two(_,_,_,K2,M2,D2)).
moved(t-1,K) :- moved_by(t-1,K,_,_).

% in_region(t-1,K): segment K is in the crossing region of the operation done
in_region(t-1,K) :- role(t-1,K,_).

% hold(t-1,K): a manipulator keeps its grasp on K and holds it still.  Only outside
% the crossing region: the region is what the operation moves.  Any other grasp is
% let go.
{ hold(t-1,K) } :- held(t-1,K), not moved(t-1,K), not in_region(t-1,K).

% ---- Define: grasps during the transition and after it -----------------------------
% grasping(t-1,K): a manipulator is on segment K during transition t-1; the number of
% them is the paper's N_m of the state at t-1
grasping(t-1,K) :- moved(t-1,K).
grasping(t-1,K) :- hold(t-1,K).

% take(t-1,K): a manipulator takes a new grasp, on K: a change of grasping point
% (the paper's N_c counts these)
take(t-1,K) :- moved(t-1,K), not held(t-1,K).

% piece(t,K,J): segment K of the state at t-1 is (part of) segment J of the state at
% t.  From effects.lp: after the old position K come the new position N (acc/3) and
% the I passages put into segment K (n_put/3), so K's rope lies in segments N..N+I;
% when the passage at K+1 is deleted, N+I runs on into the next old segment (merge).
piece(t,K,J) :- acc(t,K,N), n_put(t,K,I), J = N..N+I.
% carry(t,K,J): the grasp on K goes with its piece of rope into segment J
1 { carry(t,K,J) : piece(t,K,J) } 1 :- grasping(t-1,K).
% held(t,J): segment J of the state at t is held
held(t,J) :- carry(t,_,J).

% ---- Test: the manipulator limit --------------------------------------------------
:- manipulators(L), #count{ K : grasping(t-1,K) } > L.

% ---- Display -----------------------------------------------------------------------
% step_value(t-1,V): the realizability (percent) of the grasp set used at t-1
step_value(t-1,V) :- use(t-1,S), option(t-1,S,V).
% the crossing region of the operation done (shown here: a #show of plan/show.lp, in
% the base part, would be grounded before any region exists)
#show region(t-1,O,R,K) : region(t-1,O,R,K), do(t-1,O).
