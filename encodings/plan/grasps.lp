% grasps.lp -- who holds which piece of rope, and how it moves, at every transition
% (paper sections 4 and 5; docs/model.md sections 5 and 6).
%
% Two program parts: hands(s), what the manipulators do during the transition from
% the state with index s, and grasps(e), what transition e (effects.lp) carries
% over to the next state.  knotasp grounds them with region(s) (the operation files'
% crossing regions) and options(s) (grasp/options.lp) once the horizon search has a
% plan of crossing states, so the search for the fewest transitions never pays for
% grasps.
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

#program hands(s).

% ---- Generate --------------------------------------------------------------------
% the operation done to the state s is the one whose grasp sets grasp/options.lp gives
chosen(s,O) :- do(s,O).

% use(s,S): the operation done to the state s is performed by grasp set S
% (grasp/options.lp)
1 { use(s,S) : option(s,S,_) } 1 :- graded(s).

% moved_by(s,K,M,D): during the transition from the state s, a manipulator grasps
% segment K of s and moves it by unit motion M,D
moved_by(s,K,M,D)    :- use(s,one(K,M,D)).
moved_by(s,K1,M1,D1) :- use(s,two(K1,M1,D1,_,_,_)).
moved_by(s,K2,M2,D2) :- use(s,two(_,_,_,K2,M2,D2)).
moved(s,K) :- moved_by(s,K,_,_).

% in_region(s,K): segment K is in the crossing region of the operation done
in_region(s,K) :- role(s,K,_).

% hold(s,K): a manipulator keeps its grasp on K and holds it still.  Only outside
% the crossing region: the region is what the operation moves.  Any other grasp is
% let go.
{ hold(s,K) } :- held(s,K), not moved(s,K), not in_region(s,K).

% ---- Define: grasps during the transition ------------------------------------------
% grasping(s,K): a manipulator is on segment K during the transition from s; the
% number of them is the paper's N_m of the state s
grasping(s,K) :- moved(s,K).
grasping(s,K) :- hold(s,K).

% take(s,K): a manipulator takes a new grasp, on K: a change of grasping point
% (the paper's N_c counts these)
take(s,K) :- moved(s,K), not held(s,K).

% ---- Test: the manipulator limit --------------------------------------------------
:- manipulators(L), #count{ K : grasping(s,K) } > L.

% ---- Display -----------------------------------------------------------------------
% step_value(s,V): the realizability (percent) of the grasp set used on the state s
step_value(s,V) :- use(s,S), option(s,S,V).
% the crossing region of the operation done (shown here: a #show of plan/show.lp, in
% the base part, would be grounded before any region exists)
#show region(s,O,R,K) : region(s,O,R,K), do(s,O).

#program grasps(e).

% ---- Define: the grasps after the transition ----------------------------------------
% piece(e,K,J): segment K of the state before transition e is (part of) segment J of
% the state after it.  From effects.lp: after the old position K come the new position
% N (acc/3) and the I passages put into segment K (n_put/3), so K's rope lies in
% segments N..N+I; when the passage at K+1 is deleted, N+I runs on into the next old
% segment (merge).
piece(e,K,J) :- acc(e,K,N), n_put(e,K,I), J = N..N+I.
% carry(e,K,J): the grasp on K goes with its piece of rope into segment J
1 { carry(e,K,J) : piece(e,K,J) } 1 :- taken(e), transition(e,S,_), grasping(S,K).
% held(T,J): segment J of the state T is held
held(T,J) :- carry(e,_,J), transition(e,_,T).

% ---- Test: a grasp is held still only to be used ------------------------------------
% A manipulator keeps holding a piece of rope only if it still holds it, moving it or
% holding it still, during the next transition: a grasp held still and then let go
% saves no grasp change and only takes a manipulator.  (Without this rule every such
% plan ties on N_c and realizability with the same plan letting go at once, and the
% solver has them all to rule out.)
:- taken(e), transition(e,S,T), hold(S,K), carry(e,K,J), not grasping(T,J).
