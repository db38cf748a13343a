% realizability_measured.lp -- the realizability table measured on the rope model
% (knotasp calibrate --states 16 --crossings 3-6 --seeds 2 --trials 6 --ops raveling;
% docs/criteria.md).
%
% The facts of grasp/realizability.lp (its header says what they mean), with the
% value of every entry that was tried replaced by the rule of succession
% (reached + 1) / (tried + 2) in percent, of the trials by the grasp set alone;
% entries not tried keep the paper's value.  Each comment gives the counts
% alone and with a second hand anchoring the rope beside the operation.
% 16 random states of 3 to 6 crossings, rope seeds 1 to 2, at most 6 grasp sets per rope;
% 384 trials, 0 ropes settled as another state before any (not counted).

#program base.

realizability("I",raveling,before,t_c,"+",  0).  % not tried: the paper's value
realizability("I",raveling,before,t_c,"-", 10).  % 0 of 8 reached; anchored 1 of 8 (paper 100)
realizability("I",raveling,before,t_p,"+",  0).  % not tried: the paper's value
realizability("I",raveling,before,t_p,"-",  0).  % not tried: the paper's value
realizability("I",raveling,before,r_c,"+",  0).  % not tried: the paper's value
realizability("I",raveling,before,r_c,"-", 10).  % 0 of 8 reached; anchored 2 of 8 (paper 50)
realizability("I",raveling,before,r_p,"+",  0).  % not tried: the paper's value
realizability("I",raveling,before,r_p,"-",  0).  % not tried: the paper's value
realizability("I",raveling,loop,t_c,"+",  0).  % not tried: the paper's value
realizability("I",raveling,loop,t_c,"-",  0).  % not tried: the paper's value
realizability("I",raveling,loop,t_p,"+",  0).  % not tried: the paper's value
realizability("I",raveling,loop,t_p,"-",  0).  % not tried: the paper's value
realizability("I",raveling,loop,r_c,"+",  0).  % not tried: the paper's value
realizability("I",raveling,loop,r_c,"-",  0).  % not tried: the paper's value
realizability("I",raveling,loop,r_p,"+",  0).  % not tried: the paper's value
realizability("I",raveling,loop,r_p,"-", 33).  % 3 of 10 reached; anchored 2 of 10 (paper 100)
realizability("I",raveling,after,t_c,"+", 25).  % 2 of 10 reached; anchored 4 of 10 (paper 100)
realizability("I",raveling,after,t_c,"-",  0).  % not tried: the paper's value
realizability("I",raveling,after,t_p,"+",  0).  % not tried: the paper's value
realizability("I",raveling,after,t_p,"-",  0).  % not tried: the paper's value
realizability("I",raveling,after,r_c,"+", 22).  % 1 of 7 reached; anchored 1 of 7 (paper 50)
realizability("I",raveling,after,r_c,"-",  0).  % not tried: the paper's value
realizability("I",raveling,after,r_p,"+",  0).  % not tried: the paper's value
realizability("I",raveling,after,r_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,lower,t_c,"+",  0).  % not tried: the paper's value
realizability("II",raveling,lower,t_c,"-",  0).  % not tried: the paper's value
realizability("II",raveling,lower,t_p,"+", 58).  % 6 of 10 reached; anchored 6 of 10 (paper 100)
realizability("II",raveling,lower,t_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,lower,r_c,"+",  0).  % not tried: the paper's value
realizability("II",raveling,lower,r_c,"-",  0).  % not tried: the paper's value
realizability("II",raveling,lower,r_p,"+",  0).  % not tried: the paper's value
realizability("II",raveling,lower,r_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,upper,t_c,"+",  0).  % not tried: the paper's value
realizability("II",raveling,upper,t_c,"-",  0).  % not tried: the paper's value
realizability("II",raveling,upper,t_p,"+", 27).  % 2 of 9 reached; anchored 3 of 9 (paper 100)
realizability("II",raveling,upper,t_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,upper,r_c,"+",  0).  % not tried: the paper's value
realizability("II",raveling,upper,r_c,"-",  0).  % not tried: the paper's value
realizability("II",raveling,upper,r_p,"+",  0).  % not tried: the paper's value
realizability("II",raveling,upper,r_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,lower_before,t_c,"+",  0).  % not tried: the paper's value
realizability("II",raveling,lower_before,t_c,"-", 18).  % 1 of 9 reached; anchored 1 of 9 (paper 50)
realizability("II",raveling,lower_before,t_p,"+",  0).  % not tried: the paper's value
realizability("II",raveling,lower_before,t_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,lower_before,r_c,"+", 17).  % 0 of 4 reached; anchored 0 of 4 (paper 50)
realizability("II",raveling,lower_before,r_c,"-", 27).  % 2 of 9 reached; anchored 2 of 9 (paper 50)
realizability("II",raveling,lower_before,r_p,"+",  0).  % not tried: the paper's value
realizability("II",raveling,lower_before,r_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,lower_after,t_c,"+", 12).  % 0 of 6 reached; anchored 1 of 6 (paper 50)
realizability("II",raveling,lower_after,t_c,"-",  0).  % not tried: the paper's value
realizability("II",raveling,lower_after,t_p,"+",  0).  % not tried: the paper's value
realizability("II",raveling,lower_after,t_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,lower_after,r_c,"+", 10).  % 0 of 8 reached; anchored 0 of 8 (paper 50)
realizability("II",raveling,lower_after,r_c,"-", 33).  % 2 of 7 reached; anchored 1 of 7 (paper 50)
realizability("II",raveling,lower_after,r_p,"+",  0).  % not tried: the paper's value
realizability("II",raveling,lower_after,r_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,upper_before,t_c,"+",  0).  % not tried: the paper's value
realizability("II",raveling,upper_before,t_c,"-", 38).  % 2 of 6 reached; anchored 2 of 6 (paper 50)
realizability("II",raveling,upper_before,t_p,"+",  0).  % not tried: the paper's value
realizability("II",raveling,upper_before,t_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,upper_before,r_c,"+", 22).  % 1 of 7 reached; anchored 1 of 7 (paper 50)
realizability("II",raveling,upper_before,r_c,"-", 33).  % 2 of 7 reached; anchored 2 of 7 (paper 50)
realizability("II",raveling,upper_before,r_p,"+",  0).  % not tried: the paper's value
realizability("II",raveling,upper_before,r_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,upper_after,t_c,"+", 67).  % 5 of 7 reached; anchored 5 of 7 (paper 50)
realizability("II",raveling,upper_after,t_c,"-",  0).  % not tried: the paper's value
realizability("II",raveling,upper_after,t_p,"+",  0).  % not tried: the paper's value
realizability("II",raveling,upper_after,t_p,"-",  0).  % not tried: the paper's value
realizability("II",raveling,upper_after,r_c,"+", 40).  % 1 of 3 reached; anchored 1 of 3 (paper 50)
realizability("II",raveling,upper_after,r_c,"-", 29).  % 1 of 5 reached; anchored 1 of 5 (paper 50)
realizability("II",raveling,upper_after,r_p,"+",  0).  % not tried: the paper's value
realizability("II",raveling,upper_after,r_p,"-",  0).  % not tried: the paper's value
realizability("III",arranging,top,t_c,"+",  0).  % not tried: the paper's value
realizability("III",arranging,top,t_c,"-",  0).  % not tried: the paper's value
realizability("III",arranging,top,t_p,"+",100).  % not tried: the paper's value
realizability("III",arranging,top,t_p,"-",  0).  % not tried: the paper's value
realizability("III",arranging,top,r_c,"+",  0).  % not tried: the paper's value
realizability("III",arranging,top,r_c,"-",  0).  % not tried: the paper's value
realizability("III",arranging,top,r_p,"+", 50).  % not tried: the paper's value
realizability("III",arranging,top,r_p,"-", 50).  % not tried: the paper's value
realizability("III",arranging,middle,t_c,"+",  0).  % not tried: the paper's value
realizability("III",arranging,middle,t_c,"-",  0).  % not tried: the paper's value
realizability("III",arranging,middle,t_p,"+",100).  % not tried: the paper's value
realizability("III",arranging,middle,t_p,"-",  0).  % not tried: the paper's value
realizability("III",arranging,middle,r_c,"+",  0).  % not tried: the paper's value
realizability("III",arranging,middle,r_c,"-",  0).  % not tried: the paper's value
realizability("III",arranging,middle,r_p,"+", 50).  % not tried: the paper's value
realizability("III",arranging,middle,r_p,"-", 50).  % not tried: the paper's value
realizability("III",arranging,bottom,t_c,"+",  0).  % not tried: the paper's value
realizability("III",arranging,bottom,t_c,"-",  0).  % not tried: the paper's value
realizability("III",arranging,bottom,t_p,"+",100).  % not tried: the paper's value
realizability("III",arranging,bottom,t_p,"-",  0).  % not tried: the paper's value
realizability("III",arranging,bottom,r_c,"+",  0).  % not tried: the paper's value
realizability("III",arranging,bottom,r_c,"-",  0).  % not tried: the paper's value
realizability("III",arranging,bottom,r_p,"+", 50).  % not tried: the paper's value
realizability("III",arranging,bottom,r_p,"-", 50).  % not tried: the paper's value
realizability("IV",raveling,tail,t_c,"+",  0).  % not tried: the paper's value
realizability("IV",raveling,tail,t_c,"-", 33).  % 3 of 10 reached; anchored 7 of 10 (paper 100)
realizability("IV",raveling,tail,t_p,"+",  0).  % not tried: the paper's value
realizability("IV",raveling,tail,t_p,"-", 13).  % 1 of 13 reached; anchored 0 of 13 (paper 50)
realizability("IV",raveling,tail,r_c,"+",  0).  % not tried: the paper's value
realizability("IV",raveling,tail,r_c,"-",  0).  % not tried: the paper's value
realizability("IV",raveling,tail,r_p,"+",  0).  % not tried: the paper's value
realizability("IV",raveling,tail,r_p,"-",  0).  % not tried: the paper's value
realizability("IV",raveling,behind,t_c,"+",  0).  % not tried: the paper's value
realizability("IV",raveling,behind,t_c,"-", 27).  % 2 of 9 reached; anchored 2 of 9 (paper 100)
realizability("IV",raveling,behind,t_p,"+",  0).  % not tried: the paper's value
realizability("IV",raveling,behind,t_p,"-",  0).  % not tried: the paper's value
realizability("IV",raveling,behind,r_c,"+",  0).  % not tried: the paper's value
realizability("IV",raveling,behind,r_c,"-",  0).  % not tried: the paper's value
realizability("IV",raveling,behind,r_p,"+",  0).  % not tried: the paper's value
realizability("IV",raveling,behind,r_p,"-",  0).  % not tried: the paper's value
realizability("I",crossing,twisted,t_c,"+",  0).  % not tried: the paper's value
realizability("I",crossing,twisted,t_c,"-",  0).  % not tried: the paper's value
realizability("I",crossing,twisted,t_p,"+",  0).  % not tried: the paper's value
realizability("I",crossing,twisted,t_p,"-",  0).  % not tried: the paper's value
realizability("I",crossing,twisted,r_c,"+",  0).  % not tried: the paper's value
realizability("I",crossing,twisted,r_c,"-", 50).  % not tried: the paper's value
realizability("I",crossing,twisted,r_p,"+",100).  % not tried: the paper's value
realizability("I",crossing,twisted,r_p,"-",  0).  % not tried: the paper's value
realizability("II",crossing,over,t_c,"+",  0).  % not tried: the paper's value
realizability("II",crossing,over,t_c,"-",  0).  % not tried: the paper's value
realizability("II",crossing,over,t_p,"+",100).  % not tried: the paper's value
realizability("II",crossing,over,t_p,"-",  0).  % not tried: the paper's value
realizability("II",crossing,over,r_c,"+",  0).  % not tried: the paper's value
realizability("II",crossing,over,r_c,"-",  0).  % not tried: the paper's value
realizability("II",crossing,over,r_p,"+",  0).  % not tried: the paper's value
realizability("II",crossing,over,r_p,"-",  0).  % not tried: the paper's value
realizability("II",crossing,under,t_c,"+",  0).  % not tried: the paper's value
realizability("II",crossing,under,t_c,"-",  0).  % not tried: the paper's value
realizability("II",crossing,under,t_p,"+",100).  % not tried: the paper's value
realizability("II",crossing,under,t_p,"-",  0).  % not tried: the paper's value
realizability("II",crossing,under,r_c,"+",  0).  % not tried: the paper's value
realizability("II",crossing,under,r_c,"-",  0).  % not tried: the paper's value
realizability("II",crossing,under,r_p,"+",  0).  % not tried: the paper's value
realizability("II",crossing,under,r_p,"-",  0).  % not tried: the paper's value
realizability("IV",crossing,tail,t_c,"+", 50).  % not tried: the paper's value
realizability("IV",crossing,tail,t_c,"-",  0).  % not tried: the paper's value
realizability("IV",crossing,tail,t_p,"+",100).  % not tried: the paper's value
realizability("IV",crossing,tail,t_p,"-",  0).  % not tried: the paper's value
realizability("IV",crossing,tail,r_c,"+",  0).  % not tried: the paper's value
realizability("IV",crossing,tail,r_c,"-",  0).  % not tried: the paper's value
realizability("IV",crossing,tail,r_p,"+",  0).  % not tried: the paper's value
realizability("IV",crossing,tail,r_p,"-",  0).  % not tried: the paper's value
realizability("IV",crossing,crossed,t_c,"+",  0).  % not tried: the paper's value
realizability("IV",crossing,crossed,t_c,"-",  0).  % not tried: the paper's value
realizability("IV",crossing,crossed,t_p,"+", 50).  % not tried: the paper's value
realizability("IV",crossing,crossed,t_p,"-",  0).  % not tried: the paper's value
realizability("IV",crossing,crossed,r_c,"+",  0).  % not tried: the paper's value
realizability("IV",crossing,crossed,r_c,"-",  0).  % not tried: the paper's value
realizability("IV",crossing,crossed,r_p,"+",  0).  % not tried: the paper's value
realizability("IV",crossing,crossed,r_p,"-",  0).  % not tried: the paper's value
realizability_pair("II",raveling,lower_before,t_c,"-",lower_after,t_c,"+", 36).  % 3 of 9 reached; anchored 3 of 9 (paper 100)
realizability_pair("II",raveling,upper_before,t_c,"-",upper_after,t_c,"+", 54).  % 6 of 11 reached; anchored 4 of 11 (paper 100)
