% show.lp -- what knotasp reads back from a model: each operation and its effect.
%   op/4, label/3            the operation, its type and kind, its printed name
%   del/3, swap/3            crossings deleted, positions swapped
%   ins/6, new_sign/4        passages inserted: ins(t,O,K,R,X,L) puts a passage of the
%                            new crossing X with layer L into segment K, R-th from its
%                            start; new_sign(t,O,X,G) gives X's type
%   region/4                 the crossing region of each operation (only when knotasp
%                            grounds the region(t) parts, for the steps of a plan)
%   option/3                 the grasp sets of the operation chosen at t (only when
%                            knotasp grounds the options(t) parts, grasp/options.lp)

#show op/4.
#show label/3.
#show del/3.
#show swap/3.
#show ins/6.
#show new_sign/4.
#show region/4.
#show option/3.
