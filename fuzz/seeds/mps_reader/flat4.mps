* strider model contact_n4_nf4
NAME contact_n4_nf4
ROWS
 N obj
 E cos_sel[1]#select-one
 G cos_sel[1]#domain
 L cos_sel[1][0]#x-bigM-upper
 G cos_sel[1][0]#x-bigM-lower
 L cos_sel[1][0]#y-bigM-upper
 G cos_sel[1][0]#y-bigM-lower
 E sin_sel[1]#select-one
 G sin_sel[1]#domain
 L sin_sel[1][0]#x-bigM-upper
 G sin_sel[1][0]#x-bigM-lower
 L sin_sel[1][0]#y-bigM-upper
 G sin_sel[1][0]#y-bigM-lower
 L sector[1].cos[0]
 L sector[1].sin[0]
 L octagon[1,0]
 L octagon[1,1]
 L octagon[1,2]
 L octagon[1,3]
 L octagon[1,4]
 L octagon[1,5]
 L octagon[1,6]
 L octagon[1,7]
 G yaw_rate[1]
 G shape[4].x
 G reach[4].x
 G shape[4].y
 G reach[4].y
 G shape[5].x
 G reach[5].x
 G shape[5].y
 G reach[5].y
 G shape[6].x
 G reach[6].x
 G shape[6].y
 G reach[6].y
 G shape[7].x
 G reach[7].x
 G shape[7].y
 G reach[7].y
 E region_one[4]
 L region[4,0].e[0]
 L region[4,0].e[1]
 L region[4,0].e[2]
 L region[4,0].e[3]
 L region[4,0].plane#bigM-upper
 G region[4,0].plane#bigM-lower
 E region_one[5]
 L region[5,0].e[0]
 L region[5,0].e[1]
 L region[5,0].e[2]
 L region[5,0].e[3]
 L region[5,0].plane#bigM-upper
 G region[5,0].plane#bigM-lower
 E region_one[6]
 L region[6,0].e[0]
 L region[6,0].e[1]
 L region[6,0].e[2]
 L region[6,0].e[3]
 L region[6,0].plane#bigM-upper
 G region[6,0].plane#bigM-lower
 E region_one[7]
 L region[7,0].e[0]
 L region[7,0].e[1]
 L region[7,0].e[2]
 L region[7,0].e[3]
 L region[7,0].plane#bigM-upper
 G region[7,0].plane#bigM-lower
 E height[4]
 G up_on[4]
 L up_off[4]
 L down_on[4]
 G down_off[4]
 E delta[4]
 E height[5]
 G up_on[5]
 L up_off[5]
 L down_on[5]
 G down_off[5]
 E delta[5]
 E height[6]
 G up_on[6]
 L up_off[6]
 L down_on[6]
 G down_off[6]
 E delta[6]
 E height[7]
 G up_on[7]
 L up_off[7]
 L down_on[7]
 G down_off[7]
 E delta[7]
 E pattern_one[1]
 E first
 G pair[4,7]
 G pair[5,6]
COLUMNS
 yaw[1] cos_sel[1]#domain 1
 yaw[1] cos_sel[1][0]#x-bigM-upper 1
 yaw[1] cos_sel[1][0]#x-bigM-lower 1
 yaw[1] sin_sel[1]#domain 1
 yaw[1] sin_sel[1][0]#x-bigM-upper 1
 yaw[1] sin_sel[1][0]#x-bigM-lower 1
 yaw[1] sin_sel[1][0]#y-bigM-upper -1
 yaw[1] sin_sel[1][0]#y-bigM-lower -1
 yaw[1] yaw_rate[1] 1
 cos[1] cos_sel[1][0]#y-bigM-upper 1
 cos[1] cos_sel[1][0]#y-bigM-lower 1
 cos[1] octagon[1,0] 1
 cos[1] octagon[1,1] 0.7071067811865476
 cos[1] octagon[1,2] 6.123233995736766e-17
 cos[1] octagon[1,3] -0.7071067811865475
 cos[1] octagon[1,4] -1
 cos[1] octagon[1,5] -0.7071067811865477
 cos[1] octagon[1,6] -1.8369701987210297e-16
 cos[1] octagon[1,7] 0.7071067811865474
 cos[1] shape[4].x -0.06659447682724785
 cos[1] shape[4].y -0.07338927480296523
 cos[1] shape[5].x -0.06659447682724785
 cos[1] shape[5].y 0.07338927480296523
 cos[1] shape[6].x 0.06659447682724785
 cos[1] shape[6].y -0.07338927480296523
 cos[1] shape[7].x 0.06659447682724785
 cos[1] shape[7].y 0.07338927480296523
 sin[1] sin_sel[1][0]#y-bigM-upper 1
 sin[1] sin_sel[1][0]#y-bigM-lower 1
 sin[1] octagon[1,1] 0.7071067811865475
 sin[1] octagon[1,2] 1
 sin[1] octagon[1,3] 0.7071067811865476
 sin[1] octagon[1,4] 1.2246467991473532e-16
 sin[1] octagon[1,5] -0.7071067811865475
 sin[1] octagon[1,6] -1
 sin[1] octagon[1,7] -0.7071067811865477
 sin[1] shape[4].x 0.07338927480296523
 sin[1] shape[4].y -0.06659447682724785
 sin[1] shape[5].x -0.07338927480296523
 sin[1] shape[5].y -0.06659447682724785
 sin[1] shape[6].x 0.07338927480296523
 sin[1] shape[6].y 0.06659447682724785
 sin[1] shape[7].x -0.07338927480296523
 sin[1] shape[7].y 0.06659447682724785
 MARKER0 'MARKER' 'INTORG'
 cos_sel[1].s[0] cos_sel[1]#select-one 1
 cos_sel[1].s[0] sector[1].cos[0] 1
 cos_sel[1].s[0] sector[1].sin[0] -1
 sin_sel[1].s[0] sin_sel[1]#select-one 1
 sin_sel[1].s[0] sin_sel[1][0]#y-bigM-upper 0.7853981633974483
 sin_sel[1].s[0] sin_sel[1][0]#y-bigM-lower -0.7853981633974483
 sin_sel[1].s[0] sector[1].cos[0] -1
 sin_sel[1].s[0] sector[1].sin[0] 1
 MARKER1 'MARKER' 'INTEND'
 f[4].x obj -6133.188953654496
 f[4].x shape[4].x 0.75
 f[4].x reach[4].x 1
 f[4].x shape[5].x -0.25
 f[4].x shape[6].x -0.25
 f[4].x shape[7].x -0.25
 f[4].x region[4,0].e[1] 1
 f[4].x region[4,0].e[3] -1
 f[4].y obj -146.77854960593046
 f[4].y shape[4].y 0.75
 f[4].y reach[4].y 1
 f[4].y shape[5].y -0.25
 f[4].y shape[6].y -0.25
 f[4].y shape[7].y -0.25
 f[4].y region[4,0].e[0] -1
 f[4].y region[4,0].e[2] 1
 f[4].z region[4,0].plane#bigM-upper 1
 f[4].z region[4,0].plane#bigM-lower 1
 f[4].z height[4] -1
 f[5].x obj -6133.188953654496
 f[5].x shape[4].x -0.25
 f[5].x shape[5].x 0.75
 f[5].x reach[5].x 1
 f[5].x shape[6].x -0.25
 f[5].x shape[7].x -0.25
 f[5].x region[5,0].e[1] 1
 f[5].x region[5,0].e[3] -1
 f[5].y obj 146.77854960593046
 f[5].y shape[4].y -0.25
 f[5].y shape[5].y 0.75
 f[5].y reach[5].y 1
 f[5].y shape[6].y -0.25
 f[5].y shape[7].y -0.25
 f[5].y region[5,0].e[0] -1
 f[5].y region[5,0].e[2] 1
 f[5].z region[5,0].plane#bigM-upper 1
 f[5].z region[5,0].plane#bigM-lower 1
 f[5].z height[5] -1
 f[6].x obj -5866.811046345504
 f[6].x shape[4].x -0.25
 f[6].x shape[5].x -0.25
 f[6].x shape[6].x 0.75
 f[6].x reach[6].x 1
 f[6].x shape[7].x -0.25
 f[6].x region[6,0].e[1] 1
 f[6].x region[6,0].e[3] -1
 f[6].y obj -146.77854960593046
 f[6].y shape[4].y -0.25
 f[6].y shape[5].y -0.25
 f[6].y shape[6].y 0.75
 f[6].y reach[6].y 1
 f[6].y shape[7].y -0.25
 f[6].y region[6,0].e[0] -1
 f[6].y region[6,0].e[2] 1
 f[6].z region[6,0].plane#bigM-upper 1
 f[6].z region[6,0].plane#bigM-lower 1
 f[6].z height[6] -1
 f[7].x obj -5866.811046345504
 f[7].x shape[4].x -0.25
 f[7].x shape[5].x -0.25
 f[7].x shape[6].x -0.25
 f[7].x shape[7].x 0.75
 f[7].x reach[7].x 1
 f[7].x region[7,0].e[1] 1
 f[7].x region[7,0].e[3] -1
 f[7].y obj 146.77854960593046
 f[7].y shape[4].y -0.25
 f[7].y shape[5].y -0.25
 f[7].y shape[6].y -0.25
 f[7].y shape[7].y 0.75
 f[7].y reach[7].y 1
 f[7].y region[7,0].e[0] -1
 f[7].y region[7,0].e[2] 1
 f[7].z region[7,0].plane#bigM-upper 1
 f[7].z region[7,0].plane#bigM-lower 1
 f[7].z height[7] -1
 MARKER2 'MARKER' 'INTORG'
 H[4,0] region_one[4] 1
 H[5,0] region_one[5] 1
 H[6,0] region_one[6] 1
 H[7,0] region_one[7] 1
 MARKER3 'MARKER' 'INTEND'
 dz[4] height[4] 1
 dz[4] up_on[4] 10
 dz[4] up_off[4] 10
 dz[4] down_on[4] 10
 dz[4] down_off[4] 10
 MARKER4 'MARKER' 'INTORG'
 up[4] up_on[4] -0.005
 up[4] delta[4] -1
 down[4] down_on[4] 0.005
 down[4] delta[4] -1
 MARKER5 'MARKER' 'INTEND'
 delta[4] obj 100
 delta[4] delta[4] 1
 delta[4] pair[4,7] -1
 dz[5] height[5] 1
 dz[5] up_on[5] 10
 dz[5] up_off[5] 10
 dz[5] down_on[5] 10
 dz[5] down_off[5] 10
 MARKER6 'MARKER' 'INTORG'
 up[5] up_on[5] -0.005
 up[5] delta[5] -1
 down[5] down_on[5] 0.005
 down[5] delta[5] -1
 MARKER7 'MARKER' 'INTEND'
 delta[5] obj 100
 delta[5] delta[5] 1
 delta[5] pair[5,6] -1
 dz[6] height[6] 1
 dz[6] up_on[6] 10
 dz[6] up_off[6] 10
 dz[6] down_on[6] 10
 dz[6] down_off[6] 10
 MARKER8 'MARKER' 'INTORG'
 up[6] up_on[6] -0.005
 up[6] delta[6] -1
 down[6] down_on[6] 0.005
 down[6] delta[6] -1
 MARKER9 'MARKER' 'INTEND'
 delta[6] obj 100
 delta[6] delta[6] 1
 delta[6] pair[5,6] -1
 dz[7] height[7] 1
 dz[7] up_on[7] 10
 dz[7] up_off[7] 10
 dz[7] down_on[7] 10
 dz[7] down_off[7] 10
 MARKER10 'MARKER' 'INTORG'
 up[7] up_on[7] -0.005
 up[7] delta[7] -1
 down[7] down_on[7] 0.005
 down[7] delta[7] -1
 MARKER11 'MARKER' 'INTEND'
 delta[7] obj 100
 delta[7] delta[7] 1
 delta[7] pair[4,7] -1
 MARKER12 'MARKER' 'INTORG'
 S[1] obj 8
 S[1] first 1
 P[1,0] obj 12
 P[1,0] pattern_one[1] 1
 P[1,1] obj 12
 P[1,1] pattern_one[1] 1
 P[1,2] obj 12
 P[1,2] pattern_one[1] 1
 P[1,3] obj 12
 P[1,3] pattern_one[1] 1
 P[1,4] obj 8
 P[1,4] pattern_one[1] 1
 P[1,4] pair[5,6] -1
 P[1,5] obj 12
 P[1,5] pattern_one[1] 1
 P[1,6] obj 12
 P[1,6] pattern_one[1] 1
 P[1,7] obj 10
 P[1,7] pattern_one[1] 1
 P[1,7] pair[5,6] -1
 P[1,35] obj 6
 P[1,35] pattern_one[1] 1
 P[1,35] pair[4,7] -1
 P[1,36] obj 6
 P[1,36] pattern_one[1] 1
 P[1,36] pair[4,7] -1
 P[1,37] obj 4
 P[1,37] pattern_one[1] 1
 P[1,37] pair[4,7] -1
 P[1,37] pair[5,6] -1
 MARKER13 'MARKER' 'INTEND'
 pair[4,7] obj 200
 pair[4,7] pair[4,7] 1
 pair[5,6] obj 200
 pair[5,6] pair[5,6] 1
RHS
 RHS obj -36039.283240000004
 RHS cos_sel[1]#select-one 1
 RHS cos_sel[1]#domain -0.5707963267948966
 RHS cos_sel[1][0]#x-bigM-upper 0.5707963267948966
 RHS cos_sel[1][0]#x-bigM-lower -0.5707963267948966
 RHS cos_sel[1][0]#y-bigM-upper 1
 RHS cos_sel[1][0]#y-bigM-lower 1
 RHS sin_sel[1]#select-one 1
 RHS sin_sel[1]#domain -1
 RHS sin_sel[1][0]#x-bigM-upper 1
 RHS sin_sel[1][0]#x-bigM-lower -1
 RHS sin_sel[1][0]#y-bigM-upper 0.7853981633974483
 RHS sin_sel[1][0]#y-bigM-lower -0.7853981633974483
 RHS octagon[1,0] 1.1107207345395915
 RHS octagon[1,1] 1.1107207345395915
 RHS octagon[1,2] 1.1107207345395915
 RHS octagon[1,3] 1.1107207345395915
 RHS octagon[1,4] 1.1107207345395915
 RHS octagon[1,5] 1.1107207345395915
 RHS octagon[1,6] 1.1107207345395915
 RHS octagon[1,7] 1.1107207345395915
 RHS yaw_rate[1] -0.39269908169872414
 RHS shape[4].x -0.01
 RHS reach[4].x -0.03340552317275215
 RHS shape[4].y -0.01
 RHS reach[4].y -0.02661072519703478
 RHS shape[5].x -0.01
 RHS reach[5].x -0.03340552317275215
 RHS shape[5].y -0.01
 RHS reach[5].y -0.17338927480296523
 RHS shape[6].x -0.01
 RHS reach[6].x -0.16659447682724787
 RHS shape[6].y -0.01
 RHS reach[6].y -0.02661072519703478
 RHS shape[7].x -0.01
 RHS reach[7].x -0.16659447682724787
 RHS shape[7].y -0.01
 RHS reach[7].y -0.17338927480296523
 RHS region_one[4] 1
 RHS region[4,0].e[0] 1
 RHS region[4,0].e[1] 8
 RHS region[4,0].e[2] 1
 RHS region[4,0].e[3] 2
 RHS region_one[5] 1
 RHS region[5,0].e[0] 1
 RHS region[5,0].e[1] 8
 RHS region[5,0].e[2] 1
 RHS region[5,0].e[3] 2
 RHS region_one[6] 1
 RHS region[6,0].e[0] 1
 RHS region[6,0].e[1] 8
 RHS region[6,0].e[2] 1
 RHS region[6,0].e[3] 2
 RHS region_one[7] 1
 RHS region[7,0].e[0] 1
 RHS region[7,0].e[1] 8
 RHS region[7,0].e[2] 1
 RHS region[7,0].e[3] 2
 RHS up_off[4] 0.005
 RHS down_off[4] -0.005
 RHS up_off[5] 0.005
 RHS down_off[5] -0.005
 RHS up_off[6] 0.005
 RHS down_off[6] -0.005
 RHS up_off[7] 0.005
 RHS down_off[7] -0.005
 RHS pattern_one[1] 1
 RHS first 1
 RHS pair[4,7] -2
 RHS pair[5,6] -2
RANGES
 RNG cos_sel[1]#domain 1.1415926535897931
 RNG sin_sel[1]#domain 2
 RNG yaw_rate[1] 0.7853981633974483
 RNG shape[4].x 0.02
 RNG reach[4].x 0.2
 RNG shape[4].y 0.02
 RNG reach[4].y 0.2
 RNG shape[5].x 0.02
 RNG reach[5].x 0.2
 RNG shape[5].y 0.02
 RNG reach[5].y 0.2
 RNG shape[6].x 0.02
 RNG reach[6].x 0.2
 RNG shape[6].y 0.02
 RNG reach[6].y 0.2
 RNG shape[7].x 0.02
 RNG reach[7].x 0.2
 RNG shape[7].y 0.02
 RNG reach[7].y 0.2
BOUNDS
 LO BND yaw[1] -0.39269908169872414
 UP BND yaw[1] 0.39269908169872414
 LO BND cos[1] -1
 UP BND cos[1] 1
 LO BND sin[1] -1
 UP BND sin[1] 1
 BV BND cos_sel[1].s[0]
 BV BND sin_sel[1].s[0]
 LO BND f[4].x -2
 UP BND f[4].x 8
 LO BND f[4].y -1
 UP BND f[4].y 1
 FX BND f[4].z 0
 LO BND f[5].x -2
 UP BND f[5].x 8
 LO BND f[5].y -1
 UP BND f[5].y 1
 FX BND f[5].z 0
 LO BND f[6].x -2
 UP BND f[6].x 8
 LO BND f[6].y -1
 UP BND f[6].y 1
 FX BND f[6].z 0
 LO BND f[7].x -2
 UP BND f[7].x 8
 LO BND f[7].y -1
 UP BND f[7].y 1
 FX BND f[7].z 0
 BV BND H[4,0]
 BV BND H[5,0]
 BV BND H[6,0]
 BV BND H[7,0]
 FX BND dz[4] 0
 BV BND up[4]
 BV BND down[4]
 UP BND delta[4] 1
 FX BND dz[5] 0
 BV BND up[5]
 BV BND down[5]
 UP BND delta[5] 1
 FX BND dz[6] 0
 BV BND up[6]
 BV BND down[6]
 UP BND delta[6] 1
 FX BND dz[7] 0
 BV BND up[7]
 BV BND down[7]
 UP BND delta[7] 1
 LO BND S[1] 1
 UP BND S[1] 4
 BV BND P[1,0]
 BV BND P[1,1]
 BV BND P[1,2]
 BV BND P[1,3]
 BV BND P[1,4]
 BV BND P[1,5]
 BV BND P[1,6]
 BV BND P[1,7]
 BV BND P[1,35]
 BV BND P[1,36]
 BV BND P[1,37]
 UP BND pair[4,7] 1
 UP BND pair[5,6] 1
QUADOBJ
 yaw[1] yaw[1] 88
 cos[1] cos[1] 0.07856648
 cos[1] f[4].x -0.1331889536544957
 cos[1] f[4].y -0.14677854960593045
 cos[1] f[5].x -0.1331889536544957
 cos[1] f[5].y 0.14677854960593045
 cos[1] f[6].x 0.13318895365449573
 cos[1] f[6].y -0.14677854960593045
 cos[1] f[7].x 0.1331889536544957
 cos[1] f[7].y 0.14677854960593045
 sin[1] sin[1] 0.07856648
 sin[1] f[4].x 0.14677854960593045
 sin[1] f[4].y -0.1331889536544957
 sin[1] f[5].x -0.14677854960593045
 sin[1] f[5].y -0.1331889536544957
 sin[1] f[6].x 0.14677854960593045
 sin[1] f[6].y 0.13318895365449573
 sin[1] f[7].x -0.14677854960593045
 sin[1] f[7].y 0.1331889536544957
 f[4].x f[4].x 2002
 f[4].y f[4].y 2002
 f[4].z f[4].z 20
 f[5].x f[5].x 2002
 f[5].y f[5].y 2002
 f[5].z f[5].z 20
 f[6].x f[6].x 2002
 f[6].y f[6].y 2002
 f[6].z f[6].z 20
 f[7].x f[7].x 2002
 f[7].y f[7].y 2002
 f[7].z f[7].z 20
ENDATA
