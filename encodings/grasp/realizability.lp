% realizability.lp -- how surely a grasped segment's unit motion performs an operation
% (paper section 4; docs/model.md section 5).  Edit this table to change what a manipulator
% is trusted to do; docs/criteria.md explains how.
%
% realizability(Type,Kind,Role,M,D,V): grasping the segment of role Role in the
%   crossing region of an operation of type Type and kind Kind (the roles of
%   region(t,O,Role,K) in ops/*.lp) and moving it by the unit motion M,D (motions.lp)
%   performs the operation with realizability V, in percent:
%     100  it does (the paper's 1)
%      50  it may, in some cases (0.5)
%       0  it cannot (0): the combination is excluded
% realizability_pair(Type,Kind,R1,M1,D1,R2,M2,D2,V): two manipulators, one on each of
%   the segments of roles R1 and R2, moving together, perform it with realizability V
%   (paper: "increasing the distance between both sides of the lower part").
%
% Every entry is written for a reference case, and knotasp turns it into the other
% cases (options.lp):
%   * the operation's crossing has type "+" (ref_sign/3 in the operation files); for
%     a crossing of type "-", the mirror image, every rotation turns the other way;
%   * an end operation (type IV) works at E_r; at E_l the rope is read the other way,
%     so T_c and R_c (taken along the central axis) change direction (reversed/2).
% So the table is mirror-consistent under the crossing type by construction; for
% operations with no single crossing (types II, III) a test checks that both
% directions of every rotation have the same value.
%
% The paper states four entries: RO_I's R_p- of the loop (1), R_c+ of the segment
% after (0.5), R_p+ of the loop (0); and Table 2: RO_IV's T_c- of the tail and of the
% segment behind it, RO_I's T_c+ of the segment after.  The others are knotasp's,
% each with its reason (listed in docs/criteria.md).

#program base.

% ---- RO_I: pull a loop out (Fig. 4(a)); roles before, loop, after ------------------
realizability("I",raveling,before,t_c,"+",  0).  % pushes rope into the loop: the sides come closer, which never undoes it
realizability("I",raveling,before,t_c,"-",100).  % pulls the two sides apart (Table 2's T_c+ of the segment after, read from the other end)
realizability("I",raveling,before,t_p,"+",  0).  % a sideways move bends the rope but keeps the loop's crossing
realizability("I",raveling,before,t_p,"-",  0).  % the same, the other way
realizability("I",raveling,before,r_c,"+",  0).  % torsion of this hand winds the loop's twist further
realizability("I",raveling,before,r_c,"-", 50).  % the paper's R_c+ of the segment after, read from the other end: may undo it
realizability("I",raveling,before,r_p,"+",  0).  % swinging a side does not carry the loop's crossing away
realizability("I",raveling,before,r_p,"-",  0).  % the same, the other way
realizability("I",raveling,loop,t_c,"+",  0).    % sliding the loop along itself keeps its crossing
realizability("I",raveling,loop,t_c,"-",  0).    % the same, the other way
realizability("I",raveling,loop,t_p,"+",  0).    % pushing the loop towards its crossing only makes it smaller
realizability("I",raveling,loop,t_p,"-",  0).    % pulling it away only makes it larger
realizability("I",raveling,loop,r_c,"+",  0).    % twisting the loop about its own axis keeps its ends crossed
realizability("I",raveling,loop,r_c,"-",  0).    % the same, the other way
realizability("I",raveling,loop,r_p,"+",  0).    % paper: turning the loop with its helix cannot undo it
realizability("I",raveling,loop,r_p,"-",100).    % paper: turning it against its helix undoes it
realizability("I",raveling,after,t_c,"+",100).   % Table 2 (T_c+ of L_{1b,r}): pulls the two sides apart
realizability("I",raveling,after,t_c,"-",  0).   % pushes rope into the loop
realizability("I",raveling,after,t_p,"+",  0).   % a sideways move keeps the crossing
realizability("I",raveling,after,t_p,"-",  0).   % the same, the other way
realizability("I",raveling,after,r_c,"+", 50).   % paper: may undo it, in some cases
realizability("I",raveling,after,r_c,"-",  0).   % torsion of this hand winds the twist further
realizability("I",raveling,after,r_p,"+",  0).   % swinging a side does not carry the crossing away
realizability("I",raveling,after,r_p,"-",  0).   % the same, the other way

% ---- RO_II: pull one strand out from under (or over) the other (Fig. 4(b)) ---------
% roles upper, lower (the bigon's sides) and the segments on either side of each.
% Turning the rope over swaps upper and lower, so their entries are the same.
realizability("II",raveling,lower,t_c,"+",  0).  % sliding the lower part along itself keeps it under the upper one
realizability("II",raveling,lower,t_c,"-",  0).  % the same, the other way
realizability("II",raveling,lower,t_p,"+",100).  % paper: moving the middle of the lower part "down", towards and across the upper part, closes the bigon
realizability("II",raveling,lower,t_p,"-",  0).  % away from the upper part: the bigon only grows
realizability("II",raveling,lower,r_c,"+",  0).  % twisting the middle in place keeps both crossings
realizability("II",raveling,lower,r_c,"-",  0).  % the same, the other way
realizability("II",raveling,lower,r_p,"+",  0).  % swinging the middle keeps it under both crossings
realizability("II",raveling,lower,r_p,"-",  0).  % the same, the other way
realizability("II",raveling,upper,t_c,"+",  0).  % as the lower part (the rope turned over)
realizability("II",raveling,upper,t_c,"-",  0).  % as the lower part
realizability("II",raveling,upper,t_p,"+",100).  % moving the middle of the upper part towards and across the lower one
realizability("II",raveling,upper,t_p,"-",  0).  % as the lower part
realizability("II",raveling,upper,r_c,"+",  0).  % as the lower part
realizability("II",raveling,upper,r_c,"-",  0).  % as the lower part
realizability("II",raveling,upper,r_p,"+",  0).  % as the lower part
realizability("II",raveling,upper,r_p,"-",  0).  % as the lower part
realizability("II",raveling,lower_before,t_c,"+",  0).  % paper: decreasing the distance between both sides never ravels it
realizability("II",raveling,lower_before,t_c,"-", 50).  % one side pulled alone: works only if the other side follows
realizability("II",raveling,lower_before,t_p,"+",  0).  % a sideways move of a side keeps the crossings
realizability("II",raveling,lower_before,t_p,"-",  0).  % the same, the other way
realizability("II",raveling,lower_before,r_c,"+", 50).  % paper: with a side twisted, "it is not predictable"
realizability("II",raveling,lower_before,r_c,"-", 50).  % the same, either hand
realizability("II",raveling,lower_before,r_p,"+",  0).  % swinging a side keeps the middle under both crossings
realizability("II",raveling,lower_before,r_p,"-",  0).  % the same, the other way
realizability("II",raveling,lower_after,t_c,"+", 50).   % one side pulled alone: works only if the other side follows
realizability("II",raveling,lower_after,t_c,"-",  0).   % paper: decreasing the distance never ravels it
realizability("II",raveling,lower_after,t_p,"+",  0).   % a sideways move of a side keeps the crossings
realizability("II",raveling,lower_after,t_p,"-",  0).   % the same, the other way
realizability("II",raveling,lower_after,r_c,"+", 50).   % paper: "the right side of the lower part is twisted": not predictable
realizability("II",raveling,lower_after,r_c,"-", 50).   % the same, either hand
realizability("II",raveling,lower_after,r_p,"+",  0).   % swinging a side keeps the middle under both crossings
realizability("II",raveling,lower_after,r_p,"-",  0).   % the same, the other way
realizability("II",raveling,upper_before,t_c,"+",  0).  % as lower_before (the rope turned over)
realizability("II",raveling,upper_before,t_c,"-", 50).  % as lower_before
realizability("II",raveling,upper_before,t_p,"+",  0).  % as lower_before
realizability("II",raveling,upper_before,t_p,"-",  0).  % as lower_before
realizability("II",raveling,upper_before,r_c,"+", 50).  % as lower_before
realizability("II",raveling,upper_before,r_c,"-", 50).  % as lower_before
realizability("II",raveling,upper_before,r_p,"+",  0).  % as lower_before
realizability("II",raveling,upper_before,r_p,"-",  0).  % as lower_before
realizability("II",raveling,upper_after,t_c,"+", 50).   % as lower_after
realizability("II",raveling,upper_after,t_c,"-",  0).   % as lower_after
realizability("II",raveling,upper_after,t_p,"+",  0).   % as lower_after
realizability("II",raveling,upper_after,t_p,"-",  0).   % as lower_after
realizability("II",raveling,upper_after,r_c,"+", 50).   % as lower_after
realizability("II",raveling,upper_after,r_c,"-", 50).   % as lower_after
realizability("II",raveling,upper_after,r_p,"+",  0).   % as lower_after
realizability("II",raveling,upper_after,r_p,"-",  0).   % as lower_after
% paper: "increasing the distance between both sides of the lower part" ravels it
realizability_pair("II",raveling,lower_before,t_c,"-",lower_after,t_c,"+",100).
realizability_pair("II",raveling,upper_before,t_c,"-",upper_after,t_c,"+",100).  % as the lower part

% ---- AO_III: move one side of a triangle across the crossing of the other two -----
% (Fig. 4(c)); roles top (above at both ends), middle, bottom (below at both)
realizability("III",arranging,top,t_c,"+",  0).    % sliding a side along itself keeps its crossings
realizability("III",arranging,top,t_c,"-",  0).    % the same, the other way
realizability("III",arranging,top,t_p,"+",100).    % towards the crossing of the other two sides: it passes over it
realizability("III",arranging,top,t_p,"-",  0).    % away from it: the triangle only grows
realizability("III",arranging,top,r_c,"+",  0).    % twisting a side in place moves no crossing
realizability("III",arranging,top,r_c,"-",  0).    % the same, the other way
realizability("III",arranging,top,r_p,"+", 50).    % swinging the side may sweep it across, in some cases
realizability("III",arranging,top,r_p,"-", 50).    % the same, either way
realizability("III",arranging,middle,t_c,"+",  0). % as the top side
realizability("III",arranging,middle,t_c,"-",  0). % as the top side
realizability("III",arranging,middle,t_p,"+",100). % it passes between the other two at their crossing
realizability("III",arranging,middle,t_p,"-",  0). % as the top side
realizability("III",arranging,middle,r_c,"+",  0). % as the top side
realizability("III",arranging,middle,r_c,"-",  0). % as the top side
realizability("III",arranging,middle,r_p,"+", 50). % as the top side
realizability("III",arranging,middle,r_p,"-", 50). % as the top side
realizability("III",arranging,bottom,t_c,"+",  0). % as the top side
realizability("III",arranging,bottom,t_c,"-",  0). % as the top side
realizability("III",arranging,bottom,t_p,"+",100). % it passes under the crossing of the other two
realizability("III",arranging,bottom,t_p,"-",  0). % as the top side
realizability("III",arranging,bottom,r_c,"+",  0). % as the top side
realizability("III",arranging,bottom,r_c,"-",  0). % as the top side
realizability("III",arranging,bottom,r_p,"+", 50). % as the top side
realizability("III",arranging,bottom,r_p,"-", 50). % as the top side

% ---- RO_IV: pull a free end back through its crossing (Fig. 4(d)), at E_r ----------
% roles tail (the end's segment) and behind (the segment before the tail's crossing)
realizability("IV",raveling,tail,t_c,"+",  0).    % pushes the end further through
realizability("IV",raveling,tail,t_c,"-",100).    % Table 2 (T_c- of L_{3b,r}): pulls the end back out
realizability("IV",raveling,tail,t_p,"+",  0).    % towards the strand it crosses: stays across it
realizability("IV",raveling,tail,t_p,"-", 50).    % sweeping the tail off the strand it crosses works if the end is short
realizability("IV",raveling,tail,r_c,"+",  0).    % twisting the tail in place
realizability("IV",raveling,tail,r_c,"-",  0).    % the same, the other way
realizability("IV",raveling,tail,r_p,"+",  0).    % swinging the tail keeps it across the strand
realizability("IV",raveling,tail,r_p,"-",  0).    % the same, the other way
realizability("IV",raveling,behind,t_c,"+",  0).  % pushes the tail further through
realizability("IV",raveling,behind,t_c,"-",100).  % Table 2 (T_c- of L_{2a,3b}): draws the tail after it, out
realizability("IV",raveling,behind,t_p,"+",  0).  % a sideways move keeps the tail across
realizability("IV",raveling,behind,t_p,"-",  0).  % the same, the other way
realizability("IV",raveling,behind,r_c,"+",  0).  % twisting in place
realizability("IV",raveling,behind,r_c,"-",  0).  % the same, the other way
realizability("IV",raveling,behind,r_p,"+",  0).  % swinging keeps the tail across
realizability("IV",raveling,behind,r_p,"-",  0).  % the same, the other way

% ---- CO_I: twist a segment into a loop (the inverse of RO_I); role twisted ----------
realizability("I",crossing,twisted,t_c,"+",  0).  % sliding along itself makes no crossing
realizability("I",crossing,twisted,t_c,"-",  0).  % the same, the other way
realizability("I",crossing,twisted,t_p,"+",  0).  % a sideways move bends it, no crossing
realizability("I",crossing,twisted,t_p,"-",  0).  % the same, the other way
realizability("I",crossing,twisted,r_c,"+",  0).  % this torsion stores the other loop's twist
realizability("I",crossing,twisted,r_c,"-", 50).  % inverse of RO_I's R_c+ (0.5): the twist may writhe into this loop
realizability("I",crossing,twisted,r_p,"+",100).  % inverse of RO_I's R_p- of the loop: turning with the helix makes it
realizability("I",crossing,twisted,r_p,"-",  0).  % the other hand makes the loop of the other type
                                                  % (another operation)

% ---- CO_II: push one segment across another, over or under (inverse of RO_II) ------
% roles over (the segment pushed across, above) and under (the one it crosses)
realizability("II",crossing,over,t_c,"+",  0).    % sliding along itself makes no crossing
realizability("II",crossing,over,t_c,"-",  0).    % the same, the other way
realizability("II",crossing,over,t_p,"+",100).    % pushed closer to the other segment and across it, over it
realizability("II",crossing,over,t_p,"-",  0).    % away from it
realizability("II",crossing,over,r_c,"+",  0).    % twisting in place
realizability("II",crossing,over,r_c,"-",  0).    % the same, the other way
realizability("II",crossing,over,r_p,"+",  0).    % a swing crosses the other segment once, or not at all
realizability("II",crossing,over,r_p,"-",  0).    % the same, the other way
realizability("II",crossing,under,t_c,"+",  0).   % as the segment over
realizability("II",crossing,under,t_c,"-",  0).   % as the segment over
realizability("II",crossing,under,t_p,"+",100).   % pushed closer to the other segment and across it, under it
realizability("II",crossing,under,t_p,"-",  0).   % as the segment over
realizability("II",crossing,under,r_c,"+",  0).   % as the segment over
realizability("II",crossing,under,r_c,"-",  0).   % as the segment over
realizability("II",crossing,under,r_p,"+",  0).   % as the segment over
realizability("II",crossing,under,r_p,"-",  0).   % as the segment over

% ---- CO_IV: lay a free end across a segment (the inverse of RO_IV), at E_r ---------
% roles tail (the end's segment) and crossed (the segment it is laid across)
realizability("IV",crossing,tail,t_c,"+", 50).    % pushing the end along its axis crosses only if it points at the segment
realizability("IV",crossing,tail,t_c,"-",  0).    % pulls the end away
realizability("IV",crossing,tail,t_p,"+",100).    % sweeping the end towards the segment lays it across
realizability("IV",crossing,tail,t_p,"-",  0).    % away from the segment
realizability("IV",crossing,tail,r_c,"+",  0).    % twisting in place
realizability("IV",crossing,tail,r_c,"-",  0).    % the same, the other way
realizability("IV",crossing,tail,r_p,"+",  0).    % a swing goes either side of the segment: unknown which
realizability("IV",crossing,tail,r_p,"-",  0).    % the same, the other way
realizability("IV",crossing,crossed,t_c,"+",  0). % sliding along itself passes no end
realizability("IV",crossing,crossed,t_c,"-",  0). % the same, the other way
realizability("IV",crossing,crossed,t_p,"+", 50). % moved towards the end, crosses it only if the end is in the way
realizability("IV",crossing,crossed,t_p,"-",  0). % away from the end
realizability("IV",crossing,crossed,r_c,"+",  0). % twisting in place
realizability("IV",crossing,crossed,r_c,"-",  0). % the same, the other way
realizability("IV",crossing,crossed,r_p,"+",  0). % a swing goes either side of the end
realizability("IV",crossing,crossed,r_p,"-",  0). % the same, the other way
