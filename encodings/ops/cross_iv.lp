% cross_iv.lp -- CO_IV, the type-IV crossing operation: the inverse of RO_IV.
%
% A free end lies in a face; it can be passed across any segment side on the
% boundary of that face, over or under, into the face beyond.  The new crossing X
% is the end's tail crossing that side.  Its type follows from the geometry: the
% direction in which the tail crosses the side, and whether the tail is above.
% Effect: a passage of X next to the end (layer Lt), and a passage of X (the other
% layer) inserted into the segment crossed.  RO_IV(X) takes the result back.

#program step(t).

% end_dart(t,E,D,S): dart D arrives at the free end E, so the end lies in D's face;
% S is +1 for E_r (the rope runs into the end) and -1 for E_l (it runs out of it)
end_dart(t,left,d(0,b),-1)  :- len(t,_), not fixed(left).
end_dart(t,right,d(M,f),1)  :- len(t,M), not fixed(right).

% tail_cross(t,E,K,X,Lt,Eps): end E may cross side d(K,X) with its tail at layer Lt,
% making a crossing of knot sign Eps
tail_cross(t,E,K,X,Lt,S*A*B) :- end_dart(t,E,D,S), inface(t,D,d(K,X)), lsign(Lt,A),
    dsign(X,B).

op(t,co_iv(E,K,X,Lt),"IV",crossing) :- tail_cross(t,E,K,X,Lt,_).
new_sign(t,co_iv(E,K,X,Lt),new(1),G) :- tail_cross(t,E,K,X,Lt,Eps), ptype(Eps,G).

% E_l: the tail is the first passage of the walk; crossing its own first segment puts
% the crossed passage right after it
ins(t,co_iv(left,K,X,Lt),0,1,new(1),Lt) :- tail_cross(t,left,K,X,Lt,_).
ins(t,co_iv(left,0,X,Lt),0,2,new(1),L2) :- tail_cross(t,left,0,X,Lt,_), flip(Lt,L2).
ins(t,co_iv(left,K,X,Lt),K,1,new(1),L2) :- tail_cross(t,left,K,X,Lt,_), flip(Lt,L2), K > 0.
% E_r: the tail is the last passage of the walk
ins(t,co_iv(right,M,X,Lt),M,2,new(1),Lt) :- tail_cross(t,right,M,X,Lt,_), len(t,M).
ins(t,co_iv(right,K,X,Lt),M,1,new(1),Lt) :- tail_cross(t,right,K,X,Lt,_), len(t,M), K < M.
ins(t,co_iv(right,K,X,Lt),K,1,new(1),L2) :- tail_cross(t,right,K,X,Lt,_), flip(Lt,L2).

#program region(t).

% the tail that is passed across, and the segment it crosses
region(t,O,tail,0; t,O,crossed,K) :- op(t,O,"IV",crossing), O = co_iv(left,K,_,_).
region(t,O,tail,M; t,O,crossed,K) :- op(t,O,"IV",crossing), O = co_iv(right,K,_,_),
    len(t,M).
% the table is mirrored by the type of the new crossing, and written for E_r
ref_sign(t,O,G) :- op(t,O,"IV",crossing), new_sign(t,O,new(1),G).
reversed(t,O)   :- op(t,O,"IV",crossing), O = co_iv(left,_,_,_).

#program name(t).

% CO_IV(X): named by the new crossing, numbered as in the result
label(t,co_iv(E,K,X,Lt),co_iv(new(1))) :- tail_cross(t,E,K,X,Lt,_).
