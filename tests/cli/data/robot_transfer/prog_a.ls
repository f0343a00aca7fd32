/PROG  PICK_A
/ATTR
COMMENT = "taught on robot A";
/MN
   1:L P[1] 100mm/sec FINE    ;
   2:L P[2] 100mm/sec FINE    ;
   3:L P[3] 100mm/sec FINE    ;
   4:L P[4] 100mm/sec FINE    ;
   5:J P[5] 100mm/sec FINE    ;
/POS
P[1]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 589.764  mm,	Y = 18.797  mm,	Z = 101.268  mm,
	W = 147.156 deg,	P = -10.740 deg,	R = 33.807 deg
};
P[2]{
   GP1:
	UF : 0, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = 715.034  mm,	Y = -223.755  mm,	Z = 240.123  mm,
	W = -120.627 deg,	P = -20.241 deg,	R = -72.262 deg
};
P[3]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -8.589  mm,	Y = 122.268  mm,	Z = 222.697  mm,
	W = 169.975 deg,	P = -68.224 deg,	R = -45.175 deg
};
P[4]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X = -112.876  mm,	Y = 139.368  mm,	Z = -141.126  mm,
	W = 161.351 deg,	P = 12.393 deg,	R = -40.275 deg
};
P[5]{
   GP1:
	UF : 0, UT : 1,
	J1= -10.000 deg,	J2= 15.000 deg,	J3= -5.000 deg,
	J4= 20.000 deg,	J5= -50.000 deg,	J6= 60.000 deg
};
/END
