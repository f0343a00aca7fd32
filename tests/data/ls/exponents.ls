/PROG  EXPONENTS
/ATTR
OWNER		= OLP;
COMMENT		= "exponent notation from an offline tool";
DEFAULT_GROUP	= 1,1,*,*,*;
/MN
   1:  UFRAME_NUM=0 ;
   2:  UTOOL_NUM=3 ;
   3:L P[1] 300mm/sec CNT50    ;
/POS
P[1]{
   GP1:
	UF : 0, UT : 3,		CONFIG : 'N U B, 0, 0, 0',
	X = -1858.578613  mm,	Y =   189.136383  mm,	Z =  2587.866211  mm,
	W =     9.367821 deg,	P =-4.710107e-01 deg,	R =    86.914360 deg,
	E1= -1499.999390  mm
   GP2:
	UF : 0, UT : 3,	
	J1= 0.000000e+00  mm,	J2= 1.250000e+02  mm,	J3= -2.500000e-01  mm
};
/END
