/PROG  TWO_DECIMALS
/ATTR
COMMENT		= "2 decimals, empty CONFIG";
DEFAULT_GROUP	= 1,*,*,*,*;
/MN
   1:L P[1] 100mm/sec FINE    ;
   2:L P[2] 100mm/sec FINE    ;
/POS
P[1]{
   GP1:
	UF : 1, UT : 1,		CONFIG : '',
	X =   -81.55  mm,	Y =     2.80  mm,	Z =    27.82  mm,
	W =   -23.66 deg,	P =   -86.72 deg,	R =    23.29 deg
};
P[2]{
   GP1:
	UF : 1, UT : 1,		CONFIG : '',
	X =    -3.08  mm,	Y =     2.09  mm,	Z =    28.50  mm,
	W =   -23.66 deg,	P =   -86.72 deg,	R =    23.29 deg
};
/END
