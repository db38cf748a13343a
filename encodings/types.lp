% types.lp -- the order of the operation types, where one step can be named by
% several operations.
%
% RO_I(C1) and RO_IV(C1) both delete the last loop at a free end: the same step.  The
% paper names such a step by the operation of lower type, and so does knotasp, in
% plans (plan/criteria.lp) and when it names the steps of a plan found backwards.

#program base.

% type_rank(Type,R): type Type ranks R, lower first
type_rank("I",1).  type_rank("II",2).  type_rank("III",3).  type_rank("IV",4).
% unranked(R): the rank of every other type (an extension's), after the built-in ones
unranked(5).
