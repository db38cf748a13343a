% edges.lp -- the grasp sets of each transition's own operation, for ranking a known
% network by a dynamic program (knotasp/search/grasp_paths.py; docs/criteria.md,
% "How the best plan is proven").
%
% network.lp's program grounds grasp/options.lp once per state, for whichever of its
% operations the plan does; here it is grounded once per transition e, as the state
% x(e) whose chosen operation is e's (a fact, so every atom below is a fact and the
% grounder alone computes it).  Nothing here is a criterion: the grasp sets, their
% values and the crossing regions are options.lp's, the pieces of rope grasps.lp's,
% the tie-break criteria.lp's; the dynamic program combines them as grasps.lp and
% criteria.lp do, and clingo's #minimize checks every plan it gives.
%
% Input: the facts of network.lp (transition/3, applied/2, grasped/1) and, for the
% state S that e leaves, the atoms of its step(S) and region(S) parts, and of
% grasps(e) (piece/3).

#program edge_options(e).

% the state x(e): the state that transition e leaves, with e's operation chosen
chosen(x(e),O)         :- applied(e,O).
op(x(e),O,Ty,Ki)       :- applied(e,O), transition(e,S,_), op(S,O,Ty,Ki).
region(x(e),O,R,K)     :- applied(e,O), transition(e,S,_), region(S,O,R,K).
ref_sign(x(e),O,G)     :- applied(e,O), transition(e,S,_), ref_sign(S,O,G).
reversed(x(e),O)       :- applied(e,O), transition(e,S,_), reversed(S,O).

% ---- Define: where a grasp can be ------------------------------------------------
% may_grasp(e,K): during transition e a manipulator may be on segment K of the state
% it leaves: K is in the crossing region (moved), or a grasp may be held there
may_grasp(e,K) :- role(x(e),K,_).
may_grasp(e,K) :- transition(e,S,_), may_hold(S,K).
% may_hold(S,K): a grasp may be held on segment K of state S: a grasp of the initial
% state, or the piece of rope a grasp during the transition into S went with
may_hold(0,K)  :- grasped(K).
may_hold(T,J)  :- may_grasp(e,K), piece(e,K,J), transition(e,_,T).
% edge_piece(e,K,J): piece/3 (grasps.lp) of the segments a grasp may be on
edge_piece(e,K,J) :- may_grasp(e,K), piece(e,K,J).
