\ strider model contact_n4_nf4
\ name yaw_1_ = yaw[1]
\ name cos_1_ = cos[1]
\ name sin_1_ = sin[1]
\ name cos_sel_1_.s_0_ = cos_sel[1].s[0]
\ name sin_sel_1_.s_0_ = sin_sel[1].s[0]
\ name f_4_.x = f[4].x
\ name f_4_.y = f[4].y
\ name f_4_.z = f[4].z
\ name f_5_.x = f[5].x
\ name f_5_.y = f[5].y
\ name f_5_.z = f[5].z
\ name f_6_.x = f[6].x
\ name f_6_.y = f[6].y
\ name f_6_.z = f[6].z
\ name f_7_.x = f[7].x
\ name f_7_.y = f[7].y
\ name f_7_.z = f[7].z
\ name H_4,0_ = H[4,0]
\ name H_5,0_ = H[5,0]
\ name H_6,0_ = H[6,0]
\ name H_7,0_ = H[7,0]
\ name dz_4_ = dz[4]
\ name up_4_ = up[4]
\ name down_4_ = down[4]
\ name delta_4_ = delta[4]
\ name dz_5_ = dz[5]
\ name up_5_ = up[5]
\ name down_5_ = down[5]
\ name delta_5_ = delta[5]
\ name dz_6_ = dz[6]
\ name up_6_ = up[6]
\ name down_6_ = down[6]
\ name delta_6_ = delta[6]
\ name dz_7_ = dz[7]
\ name up_7_ = up[7]
\ name down_7_ = down[7]
\ name delta_7_ = delta[7]
\ name S_1_ = S[1]
\ name P_1,0_ = P[1,0]
\ name P_1,1_ = P[1,1]
\ name P_1,2_ = P[1,2]
\ name P_1,3_ = P[1,3]
\ name P_1,4_ = P[1,4]
\ name P_1,5_ = P[1,5]
\ name P_1,6_ = P[1,6]
\ name P_1,7_ = P[1,7]
\ name P_1,35_ = P[1,35]
\ name P_1,36_ = P[1,36]
\ name P_1,37_ = P[1,37]
\ name pair_4,7_ = pair[4,7]
\ name pair_5,6_ = pair[5,6]
\ name cos_sel_1_#select_one = cos_sel[1]#select-one
\ name cos_sel_1_#domain#lo = cos_sel[1]#domain#lo
\ name cos_sel_1_#domain#hi = cos_sel[1]#domain#hi
\ name cos_sel_1__0_#x_bigM_upper = cos_sel[1][0]#x-bigM-upper
\ name cos_sel_1__0_#x_bigM_lower = cos_sel[1][0]#x-bigM-lower
\ name cos_sel_1__0_#y_bigM_upper = cos_sel[1][0]#y-bigM-upper
\ name cos_sel_1__0_#y_bigM_lower = cos_sel[1][0]#y-bigM-lower
\ name sin_sel_1_#select_one = sin_sel[1]#select-one
\ name sin_sel_1_#domain#lo = sin_sel[1]#domain#lo
\ name sin_sel_1_#domain#hi = sin_sel[1]#domain#hi
\ name sin_sel_1__0_#x_bigM_upper = sin_sel[1][0]#x-bigM-upper
\ name sin_sel_1__0_#x_bigM_lower = sin_sel[1][0]#x-bigM-lower
\ name sin_sel_1__0_#y_bigM_upper = sin_sel[1][0]#y-bigM-upper
\ name sin_sel_1__0_#y_bigM_lower = sin_sel[1][0]#y-bigM-lower
\ name sector_1_.cos_0_ = sector[1].cos[0]
\ name sector_1_.sin_0_ = sector[1].sin[0]
\ name octagon_1,0_ = octagon[1,0]
\ name octagon_1,1_ = octagon[1,1]
\ name octagon_1,2_ = octagon[1,2]
\ name octagon_1,3_ = octagon[1,3]
\ name octagon_1,4_ = octagon[1,4]
\ name octagon_1,5_ = octagon[1,5]
\ name octagon_1,6_ = octagon[1,6]
\ name octagon_1,7_ = octagon[1,7]
\ name yaw_rate_1_#lo = yaw_rate[1]#lo
\ name yaw_rate_1_#hi = yaw_rate[1]#hi
\ name shape_4_.x#lo = shape[4].x#lo
\ name shape_4_.x#hi = shape[4].x#hi
\ name reach_4_.x#lo = reach[4].x#lo
\ name reach_4_.x#hi = reach[4].x#hi
\ name shape_4_.y#lo = shape[4].y#lo
\ name shape_4_.y#hi = shape[4].y#hi
\ name reach_4_.y#lo = reach[4].y#lo
\ name reach_4_.y#hi = reach[4].y#hi
\ name shape_5_.x#lo = shape[5].x#lo
\ name shape_5_.x#hi = shape[5].x#hi
\ name reach_5_.x#lo = reach[5].x#lo
\ name reach_5_.x#hi = reach[5].x#hi
\ name shape_5_.y#lo = shape[5].y#lo
\ name shape_5_.y#hi = shape[5].y#hi
\ name reach_5_.y#lo = reach[5].y#lo
\ name reach_5_.y#hi = reach[5].y#hi
\ name shape_6_.x#lo = shape[6].x#lo
\ name shape_6_.x#hi = shape[6].x#hi
\ name reach_6_.x#lo = reach[6].x#lo
\ name reach_6_.x#hi = reach[6].x#hi
\ name shape_6_.y#lo = shape[6].y#lo
\ name shape_6_.y#hi = shape[6].y#hi
\ name reach_6_.y#lo = reach[6].y#lo
\ name reach_6_.y#hi = reach[6].y#hi
\ name shape_7_.x#lo = shape[7].x#lo
\ name shape_7_.x#hi = shape[7].x#hi
\ name reach_7_.x#lo = reach[7].x#lo
\ name reach_7_.x#hi = reach[7].x#hi
\ name shape_7_.y#lo = shape[7].y#lo
\ name shape_7_.y#hi = shape[7].y#hi
\ name reach_7_.y#lo = reach[7].y#lo
\ name reach_7_.y#hi = reach[7].y#hi
\ name region_one_4_ = region_one[4]
\ name region_4,0_.e_0_ = region[4,0].e[0]
\ name region_4,0_.e_1_ = region[4,0].e[1]
\ name region_4,0_.e_2_ = region[4,0].e[2]
\ name region_4,0_.e_3_ = region[4,0].e[3]
\ name region_4,0_.plane#bigM_upper = region[4,0].plane#bigM-upper
\ name region_4,0_.plane#bigM_lower = region[4,0].plane#bigM-lower
\ name region_one_5_ = region_one[5]
\ name region_5,0_.e_0_ = region[5,0].e[0]
\ name region_5,0_.e_1_ = region[5,0].e[1]
\ name region_5,0_.e_2_ = region[5,0].e[2]
\ name region_5,0_.e_3_ = region[5,0].e[3]
\ name region_5,0_.plane#bigM_upper = region[5,0].plane#bigM-upper
\ name region_5,0_.plane#bigM_lower = region[5,0].plane#bigM-lower
\ name region_one_6_ = region_one[6]
\ name region_6,0_.e_0_ = region[6,0].e[0]
\ name region_6,0_.e_1_ = region[6,0].e[1]
\ name region_6,0_.e_2_ = region[6,0].e[2]
\ name region_6,0_.e_3_ = region[6,0].e[3]
\ name region_6,0_.plane#bigM_upper = region[6,0].plane#bigM-upper
\ name region_6,0_.plane#bigM_lower = region[6,0].plane#bigM-lower
\ name region_one_7_ = region_one[7]
\ name region_7,0_.e_0_ = region[7,0].e[0]
\ name region_7,0_.e_1_ = region[7,0].e[1]
\ name region_7,0_.e_2_ = region[7,0].e[2]
\ name region_7,0_.e_3_ = region[7,0].e[3]
\ name region_7,0_.plane#bigM_upper = region[7,0].plane#bigM-upper
\ name region_7,0_.plane#bigM_lower = region[7,0].plane#bigM-lower
\ name height_4_ = height[4]
\ name up_on_4_ = up_on[4]
\ name up_off_4_ = up_off[4]
\ name down_on_4_ = down_on[4]
\ name down_off_4_ = down_off[4]
\ name delta_4_ = delta[4]
\ name height_5_ = height[5]
\ name up_on_5_ = up_on[5]
\ name up_off_5_ = up_off[5]
\ name down_on_5_ = down_on[5]
\ name down_off_5_ = down_off[5]
\ name delta_5_ = delta[5]
\ name height_6_ = height[6]
\ name up_on_6_ = up_on[6]
\ name up_off_6_ = up_off[6]
\ name down_on_6_ = down_on[6]
\ name down_off_6_ = down_off[6]
\ name delta_6_ = delta[6]
\ name height_7_ = height[7]
\ name up_on_7_ = up_on[7]
\ name up_off_7_ = up_off[7]
\ name down_on_7_ = down_on[7]
\ name down_off_7_ = down_off[7]
\ name delta_7_ = delta[7]
\ name pattern_one_1_ = pattern_one[1]
\ name pair_4,7_ = pair[4,7]
\ name pair_5,6_ = pair[5,6]
Minimize
 obj: - 6133.188953654496 f_4_.x - 146.77854960593046 f_4_.y - 6133.188953654496 f_5_.x + 146.77854960593046 f_5_.y - 5866.811046345504 f_6_.x - 146.77854960593046 f_6_.y - 5866.811046345504 f_7_.x + 146.77854960593046 f_7_.y + 100 delta_4_ + 100 delta_5_ + 100 delta_6_ + 100 delta_7_ + 8 S_1_ + 12 P_1,0_ + 12 P_1,1_ + 12 P_1,2_ + 12 P_1,3_ + 8 P_1,4_ + 12 P_1,5_ + 12 P_1,6_ + 10 P_1,7_ + 6 P_1,35_ + 6 P_1,36_ + 4 P_1,37_ + 200 pair_4,7_ + 200 pair_5,6_ + [ 88 yaw_1_ ^ 2 + 0.07856648 cos_1_ ^ 2 - 0.2663779073089914 cos_1_ * f_4_.x - 0.2935570992118609 cos_1_ * f_4_.y - 0.2663779073089914 cos_1_ * f_5_.x + 0.2935570992118609 cos_1_ * f_5_.y + 0.26637790730899147 cos_1_ * f_6_.x - 0.2935570992118609 cos_1_ * f_6_.y + 0.2663779073089914 cos_1_ * f_7_.x + 0.2935570992118609 cos_1_ * f_7_.y + 0.07856648 sin_1_ ^ 2 + 0.2935570992118609 sin_1_ * f_4_.x - 0.2663779073089914 sin_1_ * f_4_.y - 0.2935570992118609 sin_1_ * f_5_.x - 0.2663779073089914 sin_1_ * f_5_.y + 0.2935570992118609 sin_1_ * f_6_.x + 0.26637790730899147 sin_1_ * f_6_.y - 0.2935570992118609 sin_1_ * f_7_.x + 0.2663779073089914 sin_1_ * f_7_.y + 2002 f_4_.x ^ 2 + 2002 f_4_.y ^ 2 + 20 f_4_.z ^ 2 + 2002 f_5_.x ^ 2 + 2002 f_5_.y ^ 2 + 20 f_5_.z ^ 2 + 2002 f_6_.x ^ 2 + 2002 f_6_.y ^ 2 + 20 f_6_.z ^ 2 + 2002 f_7_.x ^ 2 + 2002 f_7_.y ^ 2 + 20 f_7_.z ^ 2 ] / 2 + 36039.283240000004
Subject To
 cos_sel_1_#select_one: 1 cos_sel_1_.s_0_ = 1
 cos_sel_1_#domain#lo: 1 yaw_1_ >= -0.5707963267948966
 cos_sel_1_#domain#hi: 1 yaw_1_ <= 0.5707963267948966
 cos_sel_1__0_#x_bigM_upper: 1 yaw_1_ <= 0.5707963267948966
 cos_sel_1__0_#x_bigM_lower: 1 yaw_1_ >= -0.5707963267948966
 cos_sel_1__0_#y_bigM_upper: 1 cos_1_ <= 1
 cos_sel_1__0_#y_bigM_lower: 1 cos_1_ >= 1
 sin_sel_1_#select_one: 1 sin_sel_1_.s_0_ = 1
 sin_sel_1_#domain#lo: 1 yaw_1_ >= -1
 sin_sel_1_#domain#hi: 1 yaw_1_ <= 1
 sin_sel_1__0_#x_bigM_upper: 1 yaw_1_ <= 1
 sin_sel_1__0_#x_bigM_lower: 1 yaw_1_ >= -1
 sin_sel_1__0_#y_bigM_upper: - 1 yaw_1_ + 1 sin_1_ + 0.7853981633974483 sin_sel_1_.s_0_ <= 0.7853981633974483
 sin_sel_1__0_#y_bigM_lower: - 1 yaw_1_ + 1 sin_1_ - 0.7853981633974483 sin_sel_1_.s_0_ >= -0.7853981633974483
 sector_1_.cos_0_: 1 cos_sel_1_.s_0_ - 1 sin_sel_1_.s_0_ <= 0
 sector_1_.sin_0_: - 1 cos_sel_1_.s_0_ + 1 sin_sel_1_.s_0_ <= 0
 octagon_1,0_: 1 cos_1_ <= 1.1107207345395915
 octagon_1,1_: 0.7071067811865476 cos_1_ + 0.7071067811865475 sin_1_ <= 1.1107207345395915
 octagon_1,2_: 6.123233995736766e-17 cos_1_ + 1 sin_1_ <= 1.1107207345395915
 octagon_1,3_: - 0.7071067811865475 cos_1_ + 0.7071067811865476 sin_1_ <= 1.1107207345395915
 octagon_1,4_: - 1 cos_1_ + 1.2246467991473532e-16 sin_1_ <= 1.1107207345395915
 octagon_1,5_: - 0.7071067811865477 cos_1_ - 0.7071067811865475 sin_1_ <= 1.1107207345395915
 octagon_1,6_: - 1.8369701987210297e-16 cos_1_ - 1 sin_1_ <= 1.1107207345395915
 octagon_1,7_: 0.7071067811865474 cos_1_ - 0.7071067811865477 sin_1_ <= 1.1107207345395915
 yaw_rate_1_#lo: 1 yaw_1_ >= -0.39269908169872414
 yaw_rate_1_#hi: 1 yaw_1_ <= 0.39269908169872414
 shape_4_.x#lo: - 0.06659447682724785 cos_1_ + 0.07338927480296523 sin_1_ + 0.75 f_4_.x - 0.25 f_5_.x - 0.25 f_6_.x - 0.25 f_7_.x >= -0.01
 shape_4_.x#hi: - 0.06659447682724785 cos_1_ + 0.07338927480296523 sin_1_ + 0.75 f_4_.x - 0.25 f_5_.x - 0.25 f_6_.x - 0.25 f_7_.x <= 0.01
 reach_4_.x#lo: 1 f_4_.x >= -0.03340552317275215
 reach_4_.x#hi: 1 f_4_.x <= 0.16659447682724787
 shape_4_.y#lo: - 0.07338927480296523 cos_1_ - 0.06659447682724785 sin_1_ + 0.75 f_4_.y - 0.25 f_5_.y - 0.25 f_6_.y - 0.25 f_7_.y >= -0.01
 shape_4_.y#hi: - 0.07338927480296523 cos_1_ - 0.06659447682724785 sin_1_ + 0.75 f_4_.y - 0.25 f_5_.y - 0.25 f_6_.y - 0.25 f_7_.y <= 0.01
 reach_4_.y#lo: 1 f_4_.y >= -0.02661072519703478
 reach_4_.y#hi: 1 f_4_.y <= 0.17338927480296523
 shape_5_.x#lo: - 0.06659447682724785 cos_1_ - 0.07338927480296523 sin_1_ - 0.25 f_4_.x + 0.75 f_5_.x - 0.25 f_6_.x - 0.25 f_7_.x >= -0.01
 shape_5_.x#hi: - 0.06659447682724785 cos_1_ - 0.07338927480296523 sin_1_ - 0.25 f_4_.x + 0.75 f_5_.x - 0.25 f_6_.x - 0.25 f_7_.x <= 0.01
 reach_5_.x#lo: 1 f_5_.x >= -0.03340552317275215
 reach_5_.x#hi: 1 f_5_.x <= 0.16659447682724787
 shape_5_.y#lo: 0.07338927480296523 cos_1_ - 0.06659447682724785 sin_1_ - 0.25 f_4_.y + 0.75 f_5_.y - 0.25 f_6_.y - 0.25 f_7_.y >= -0.01
 shape_5_.y#hi: 0.07338927480296523 cos_1_ - 0.06659447682724785 sin_1_ - 0.25 f_4_.y + 0.75 f_5_.y - 0.25 f_6_.y - 0.25 f_7_.y <= 0.01
 reach_5_.y#lo: 1 f_5_.y >= -0.17338927480296523
 reach_5_.y#hi: 1 f_5_.y <= 0.02661072519703478
 shape_6_.x#lo: 0.06659447682724785 cos_1_ + 0.07338927480296523 sin_1_ - 0.25 f_4_.x - 0.25 f_5_.x + 0.75 f_6_.x - 0.25 f_7_.x >= -0.01
 shape_6_.x#hi: 0.06659447682724785 cos_1_ + 0.07338927480296523 sin_1_ - 0.25 f_4_.x - 0.25 f_5_.x + 0.75 f_6_.x - 0.25 f_7_.x <= 0.01
 reach_6_.x#lo: 1 f_6_.x >= -0.16659447682724787
 reach_6_.x#hi: 1 f_6_.x <= 0.03340552317275215
 shape_6_.y#lo: - 0.07338927480296523 cos_1_ + 0.06659447682724785 sin_1_ - 0.25 f_4_.y - 0.25 f_5_.y + 0.75 f_6_.y - 0.25 f_7_.y >= -0.01
 shape_6_.y#hi: - 0.07338927480296523 cos_1_ + 0.06659447682724785 sin_1_ - 0.25 f_4_.y - 0.25 f_5_.y + 0.75 f_6_.y - 0.25 f_7_.y <= 0.01
 reach_6_.y#lo: 1 f_6_.y >= -0.02661072519703478
 reach_6_.y#hi: 1 f_6_.y <= 0.17338927480296523
 shape_7_.x#lo: 0.06659447682724785 cos_1_ - 0.07338927480296523 sin_1_ - 0.25 f_4_.x - 0.25 f_5_.x - 0.25 f_6_.x + 0.75 f_7_.x >= -0.01
 shape_7_.x#hi: 0.06659447682724785 cos_1_ - 0.07338927480296523 sin_1_ - 0.25 f_4_.x - 0.25 f_5_.x - 0.25 f_6_.x + 0.75 f_7_.x <= 0.01
 reach_7_.x#lo: 1 f_7_.x >= -0.16659447682724787
 reach_7_.x#hi: 1 f_7_.x <= 0.03340552317275215
 shape_7_.y#lo: 0.07338927480296523 cos_1_ + 0.06659447682724785 sin_1_ - 0.25 f_4_.y - 0.25 f_5_.y - 0.25 f_6_.y + 0.75 f_7_.y >= -0.01
 shape_7_.y#hi: 0.07338927480296523 cos_1_ + 0.06659447682724785 sin_1_ - 0.25 f_4_.y - 0.25 f_5_.y - 0.25 f_6_.y + 0.75 f_7_.y <= 0.01
 reach_7_.y#lo: 1 f_7_.y >= -0.17338927480296523
 reach_7_.y#hi: 1 f_7_.y <= 0.02661072519703478
 region_one_4_: 1 H_4,0_ = 1
 region_4,0_.e_0_: - 1 f_4_.y <= 1
 region_4,0_.e_1_: 1 f_4_.x <= 8
 region_4,0_.e_2_: 1 f_4_.y <= 1
 region_4,0_.e_3_: - 1 f_4_.x <= 2
 region_4,0_.plane#bigM_upper: 1 f_4_.z <= 0
 region_4,0_.plane#bigM_lower: 1 f_4_.z >= 0
 region_one_5_: 1 H_5,0_ = 1
 region_5,0_.e_0_: - 1 f_5_.y <= 1
 region_5,0_.e_1_: 1 f_5_.x <= 8
 region_5,0_.e_2_: 1 f_5_.y <= 1
 region_5,0_.e_3_: - 1 f_5_.x <= 2
 region_5,0_.plane#bigM_upper: 1 f_5_.z <= 0
 region_5,0_.plane#bigM_lower: 1 f_5_.z >= 0
 region_one_6_: 1 H_6,0_ = 1
 region_6,0_.e_0_: - 1 f_6_.y <= 1
 region_6,0_.e_1_: 1 f_6_.x <= 8
 region_6,0_.e_2_: 1 f_6_.y <= 1
 region_6,0_.e_3_: - 1 f_6_.x <= 2
 region_6,0_.plane#bigM_upper: 1 f_6_.z <= 0
 region_6,0_.plane#bigM_lower: 1 f_6_.z >= 0
 region_one_7_: 1 H_7,0_ = 1
 region_7,0_.e_0_: - 1 f_7_.y <= 1
 region_7,0_.e_1_: 1 f_7_.x <= 8
 region_7,0_.e_2_: 1 f_7_.y <= 1
 region_7,0_.e_3_: - 1 f_7_.x <= 2
 region_7,0_.plane#bigM_upper: 1 f_7_.z <= 0
 region_7,0_.plane#bigM_lower: 1 f_7_.z >= 0
 height_4_: - 1 f_4_.z + 1 dz_4_ = 0
 up_on_4_: 10 dz_4_ - 0.005 up_4_ >= 0
 up_off_4_: 10 dz_4_ <= 0.005
 down_on_4_: 10 dz_4_ + 0.005 down_4_ <= 0
 down_off_4_: 10 dz_4_ >= -0.005
 delta_4_: - 1 up_4_ - 1 down_4_ + 1 delta_4_ = 0
 height_5_: - 1 f_5_.z + 1 dz_5_ = 0
 up_on_5_: 10 dz_5_ - 0.005 up_5_ >= 0
 up_off_5_: 10 dz_5_ <= 0.005
 down_on_5_: 10 dz_5_ + 0.005 down_5_ <= 0
 down_off_5_: 10 dz_5_ >= -0.005
 delta_5_: - 1 up_5_ - 1 down_5_ + 1 delta_5_ = 0
 height_6_: - 1 f_6_.z + 1 dz_6_ = 0
 up_on_6_: 10 dz_6_ - 0.005 up_6_ >= 0
 up_off_6_: 10 dz_6_ <= 0.005
 down_on_6_: 10 dz_6_ + 0.005 down_6_ <= 0
 down_off_6_: 10 dz_6_ >= -0.005
 delta_6_: - 1 up_6_ - 1 down_6_ + 1 delta_6_ = 0
 height_7_: - 1 f_7_.z + 1 dz_7_ = 0
 up_on_7_: 10 dz_7_ - 0.005 up_7_ >= 0
 up_off_7_: 10 dz_7_ <= 0.005
 down_on_7_: 10 dz_7_ + 0.005 down_7_ <= 0
 down_off_7_: 10 dz_7_ >= -0.005
 delta_7_: - 1 up_7_ - 1 down_7_ + 1 delta_7_ = 0
 pattern_one_1_: 1 P_1,0_ + 1 P_1,1_ + 1 P_1,2_ + 1 P_1,3_ + 1 P_1,4_ + 1 P_1,5_ + 1 P_1,6_ + 1 P_1,7_ + 1 P_1,35_ + 1 P_1,36_ + 1 P_1,37_ = 1
 first: 1 S_1_ = 1
 pair_4,7_: - 1 delta_4_ - 1 delta_7_ - 1 P_1,35_ - 1 P_1,36_ - 1 P_1,37_ + 1 pair_4,7_ >= -2
 pair_5,6_: - 1 delta_5_ - 1 delta_6_ - 1 P_1,4_ - 1 P_1,7_ - 1 P_1,37_ + 1 pair_5,6_ >= -2
Bounds
 -0.39269908169872414 <= yaw_1_ <= 0.39269908169872414
 -1 <= cos_1_ <= 1
 -1 <= sin_1_ <= 1
 0 <= cos_sel_1_.s_0_ <= 1
 0 <= sin_sel_1_.s_0_ <= 1
 -2 <= f_4_.x <= 8
 -1 <= f_4_.y <= 1
 f_4_.z = 0
 -2 <= f_5_.x <= 8
 -1 <= f_5_.y <= 1
 f_5_.z = 0
 -2 <= f_6_.x <= 8
 -1 <= f_6_.y <= 1
 f_6_.z = 0
 -2 <= f_7_.x <= 8
 -1 <= f_7_.y <= 1
 f_7_.z = 0
 0 <= H_4,0_ <= 1
 0 <= H_5,0_ <= 1
 0 <= H_6,0_ <= 1
 0 <= H_7,0_ <= 1
 dz_4_ = 0
 0 <= up_4_ <= 1
 0 <= down_4_ <= 1
 0 <= delta_4_ <= 1
 dz_5_ = 0
 0 <= up_5_ <= 1
 0 <= down_5_ <= 1
 0 <= delta_5_ <= 1
 dz_6_ = 0
 0 <= up_6_ <= 1
 0 <= down_6_ <= 1
 0 <= delta_6_ <= 1
 dz_7_ = 0
 0 <= up_7_ <= 1
 0 <= down_7_ <= 1
 0 <= delta_7_ <= 1
 1 <= S_1_ <= 4
 0 <= P_1,0_ <= 1
 0 <= P_1,1_ <= 1
 0 <= P_1,2_ <= 1
 0 <= P_1,3_ <= 1
 0 <= P_1,4_ <= 1
 0 <= P_1,5_ <= 1
 0 <= P_1,6_ <= 1
 0 <= P_1,7_ <= 1
 0 <= P_1,35_ <= 1
 0 <= P_1,36_ <= 1
 0 <= P_1,37_ <= 1
 0 <= pair_4,7_ <= 1
 0 <= pair_5,6_ <= 1
General
 S_1_
Binary
 cos_sel_1_.s_0_ sin_sel_1_.s_0_ H_4,0_ H_5,0_ H_6,0_ H_7,0_ up_4_ down_4_ up_5_ down_5_ up_6_ down_6_ up_7_ down_7_ P_1,0_ P_1,1_ P_1,2_ P_1,3_ P_1,4_ P_1,5_ P_1,6_ P_1,7_ P_1,35_ P_1,36_ P_1,37_
End
