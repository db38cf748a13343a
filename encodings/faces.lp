% faces.lp -- the segments and the whole faces of the state at step t, as orbits of
% next/3.
%
% Only the crossing operations need whole faces (an end or a segment is moved across
% a face); the raveling and arranging operations look at bigons and triangles only,
% which next/3 tells locally.  knotasp loads this file with the crossing operations.

#program step(t).

% seg(t,K): segment K (0..M) of the state at t, from position K to K+1 (state.lp)
seg(t,0..M) :- len(t,M).

% dart(t,D): D is a dart of the state at t
dart(t,d(K,f)) :- seg(t,K).
dart(t,d(K,b)) :- seg(t,K).

% inface(t,D,E): dart E lies on the boundary of the face of dart D (the face on D's left)
inface(t,D,D) :- dart(t,D).
inface(t,D,F) :- inface(t,D,E), next(t,E,F).
