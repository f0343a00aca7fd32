/PROG  SIX_DECIMALS
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "CRX-style 6 decimals";
DEFAULT_GROUP	= 1,*,*,*,*;
/MN
   1:  UFRAME_NUM=2 ;
   2:  UTOOL_NUM=1 ;
   3:L P[1:"LtPal1"] 200mm/sec FINE    ;
   4:L P[2:"LtPal2"] 200mm/sec FINE    ;
   5:L P[3] 200mm/sec CNT100    ;
/POS
P[1:"LtPal1"]{
   GP1:
	UF : 2, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =   690.000000  mm,	Y =   990.000000  mm,	Z =   680.000000  mm,
	W =   180.000000 deg,	P =     0.000000 deg,	R =   -90.000000 deg
};
P[2:"LtPal2"]{
   GP1:
	UF : 2, UT : 1,		CONFIG : 'N U T, 0, 0, 0',
	X =  -109.314148  mm,	Y =   990.000000  mm,	Z =   680.000000  mm,
	W =  -180.000000 deg,	P =     0.000000 deg,	R =    90.000000 deg
};
P[3]{
   GP1:
	UF : 2, UT : 1,		CONFIG : 'F U T, 0, 0, 1',
	X =   512.731902  mm,	Y =  -401.006215  mm,	Z =   355.250013  mm,
	W =   178.737549 deg,	P =   -12.004471 deg,	R =    33.918206 deg
};
/END
