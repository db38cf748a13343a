% motions.lp -- the eight unit motions of a grasped segment (paper section 4, Table 1).
%
% A manipulator grasps a segment (never a crossing) and moves it by one unit motion:
% a translation T or a rotation R, about or along an axis that is parallel (c, the
% rope's central axis) or perpendicular (p) to the rope, in direction + or -.
% The rope's central axial vector points along the walk, from E_l towards E_r.
%
%   T_c+  translation along the central axial vector       T_c-  ... against it
%   T_p+  translation closer to another part of the rope   T_p-  ... away from it
%   R_c+  left-hand helix torsion about the central axis   R_c-  right-hand torsion
%   R_p+  left-hand helix rotation about a perpendicular   R_p-  right-hand rotation
%         axis
%
% The directions of rotations are helix handedness, like the crossing types "+" and
% "-" (README, "Sign convention"), so mirroring a state (every crossing type changed)
% turns every rotation the other way.

#program base.

% motion(M,D): unit motion M (t_c, t_p, r_c, r_p) in direction D ("+" or "-");
% printed T_c+, T_p-, ...
motion(M,D) :- M = (t_c;t_p;r_c;r_p), D = ("+";"-").

% rotation(M): M turns the segment (its direction is a helix handedness)
rotation(r_c).  rotation(r_p).
% along_axis(M): M's direction is taken with respect to the central axial vector, so
% it changes when the rope is read from the other end
along_axis(t_c).  along_axis(r_c).

% opposite(D,D2): the other direction
opposite("+","-").  opposite("-","+").
