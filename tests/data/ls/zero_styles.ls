/PROG  ZERO_STYLES
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "zeros as controllers print them";
PROG_SIZE	= 812;
DEFAULT_GROUP	= 1,*,*,*,*;
CONTROL_CODE	= 00000000 00000000;
/MN
   1:  UFRAME_NUM=1 ;
   2:  UTOOL_NUM=1 ;
   3:J P[1] 100% FINE    ;
   4:L P[2] 500mm/sec CNT50    ;
   5:L P[3] 500mm/sec FINE    ;
   6:J P[4] 50% FINE    ;
/POS
P[1]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =   420.000  mm,	Y =  -150.000  mm,	Z =   210.000  mm,
	W =  -180.000 deg,	P =      .000 deg,	R =   -90.000 deg
};
P[2]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =   455.120  mm,	Y =      .000  mm,	Z =   198.500  mm,
	W =   180.000 deg,	P =     -.000 deg,	R =    -.000 deg
};
P[3]{
   GP1:
	UF : 1, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =   -50.000  mm,	Y =     0.000  mm,	Z =   250.000  mm,
	W =   180.000 deg,	P =     0.000 deg,	R =   179.999 deg
};
P[4]{
   GP1:
	UF : 1, UT : 1,
	J1=      .000 deg,	J2=   -53.990 deg,	J3=     -.000 deg,
	J4=     0.000 deg,	J5=   -90.000 deg,	J6=     -.000 deg
};
/END
