% horizon.lp -- the plan: one operation per time step (docs/model.md sections 3 and 4).
%
% Planning grounds, for horizon t = 0, 1, 2, ... (clingo multi-shot, incremental):
%   step(t-1) for t >= 1: the operations that apply to the state at t-1 (state.lp,
%             ops/*.lp); grounded only once the horizon passes t-1, so the state at
%             the horizon never pays for operations it cannot use
%   trans(t)  for t >= 1: one operation applied to the state at t-1 (this file), and
%   edit(t)   its effect, the state at t (effects.lp)
%   target(t) which via states and goal the state at t is (goal.lp)
%   check(t)  the goal at horizon t, under the external query(t) (goal.lp)
% The state at 0 is given as facts crossing(0,C,O,U,G) and len(0,M) (see state.lp),
% with
%   max_len(L)   no state of the plan has more than L passages (L = 2 x the crossing
%                bound: the most crossings of the initial, via and goal states, or
%                --max-crossings)
% Iterative deepening: knotasp solves with query(0), query(1), ... in turn, so the first
% horizon with a model is the fewest transitions N_t, and every smaller one was proved
% to have none.

#program trans(t).

% ---- Generate --------------------------------------------------------------------
% do(S,O): operation O is applied to the state with index S (here the state at step
% S, and the transition S -> S+1).  Exactly one per transition: a plan of horizon t
% has N_t = t.
1 { do(t-1,O) : op(t-1,O,_,_) } 1.

% ---- Define: transition t, as effects.lp and grasps.lp take it ---------------------
% transition(t,t-1,t): transition t goes from the state at t-1 to the state at t;
% taken(t): it is part of the plan (every one is, here; network.lp chooses);
% applied(t,O): it applies the operation done
transition(t,t-1,t).
taken(t).
applied(t,O) :- do(t-1,O).

#program criteria(h).

% plan_state(h,S) / last_state(h,S): the states of a plan of horizon h before its
% last one, and its last one (plan/criteria.lp ranks over them)
plan_state(h,T) :- T = 0..h-1.
last_state(h,h).

#program base.

% ---- Display: the state at every step (the search reads the plan from it) -------
#show at/4.
#show sign/3.

#program trans(t).

% ---- Heuristic (clingo --heuristic=Domain): search toward the goal's crossings ---
% Which operations are tried first changes how fast a plan is found, never which
% plans exist nor the proof that no shorter one does.  When the goal has fewer
% crossings than the initial state, the operations that delete the most are tried
% first; when it has more, those that add the most.
% toward(fewer|more): the goal has fewer / more crossings than the initial state
toward(fewer) :- goal(G), goal_len(G,MG), len(0,M), MG < M.
toward(more)  :- goal(G), goal_len(G,MG), len(0,M), MG > M.
% deletes(T,O,N) / adds(T,O,N): operation O of the state at T deletes / adds N crossings
deletes(t-1,O,N) :- op(t-1,O,_,_), toward(fewer), N = #count{ C : del(t-1,O,C) }, N > 0.
adds(t-1,O,N)    :- op(t-1,O,_,_), toward(more), N = #count{ X : new_sign(t-1,O,X,_) }, N > 0.
#heuristic do(t-1,O) : deletes(t-1,O,N). [N,true]
#heuristic do(t-1,O) : adds(t-1,O,N).    [N,true]
