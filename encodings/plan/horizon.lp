% horizon.lp -- the plan: one operation per time step (MODEL.md sections 3 and 4).
%
% Planning grounds, for t = 0, 1, 2, ... (clingo multi-shot, incremental horizon):
%   step(t)   the state at t and the operations that apply to it (state.lp, ops/*.lp)
%   trans(t)  for t >= 1: one operation applied to the state at t-1 (this file), and
%             its effect, the state at t (effects.lp)
%   check(t)  the goal at horizon t, under the external query(t) (goal.lp)
% The state at 0 is given as facts at(0,P,C,L), sign(0,C,G), len(0,M) (see state.lp),
% with
%   max_len(L)   no state of the plan has more than L passages (L = 2 x the crossing
%                bound: the most crossings of the initial, via and goal states, or
%                --max-crossings)
% Iterative deepening: knotasp solves with query(0), query(1), ... in turn, so the first
% horizon with a model is the fewest transitions N_t, and every smaller one was proved
% to have none.

#program trans(t).

% ---- Generate --------------------------------------------------------------------
% do(T,O): operation O is applied to the state at step T (the transition T -> T+1).
% Exactly one per transition: a plan of horizon t has N_t = t.
1 { do(t-1,O) : op(t-1,O,_,_) } 1.
