/PROG  CALIB_TOOL
/ATTR
COMMENT = "compensation, UT 1";
/MN
   1:  UTOOL_NUM=1 ;
   2:L P[1] 100mm/sec FINE    ;
   3:L P[2] 100mm/sec FINE    ;
   4:L P[3] 100mm/sec FINE    ;
/POS
P[1]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 667.061  mm,	Y = 118.318  mm,	Z = 99.214  mm,
	W = 132.929 deg,	P = -39.694 deg,	R = 81.032 deg
};
P[2]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 708.463  mm,	Y = -290.362  mm,	Z = 285.510  mm,
	W = -75.970 deg,	P = -68.449 deg,	R = -120.903 deg
};
P[3]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 545.755  mm,	Y = 170.346  mm,	Z = 370.208  mm,
	W = 81.855 deg,	P = -65.240 deg,	R = 96.013 deg
};
/END
