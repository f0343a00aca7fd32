/PROG  PALLET_STACK
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "palletizing points in /APPL";
DEFAULT_GROUP	= 1,*,*,*,*;
/APPL
Palletizing[1];
	CONFIG:
		PALLETIZING-B_1 "STACK" ;
		TYPE = 	PALLET ;
		INCR = 	1 ;
		PAL REG   = 	1 ;
		ORDER  = 	RCL ;
		ROWS    = 	[2] ;
		COLUMNS = 	[1] ;
		LAYERS  = 	[3] ;
		AUXILIARY POS = [NO ] ;
		APPR = 1 ;
		RTRT = 1 ;
	BOTTOM:
		P [1,1,1]{
		     GP1:
			 UF : 1, UT : 2,    CONFIG : 'N U T, 0, 0, 0',
			 X =  300.000  mm,  Y = -150.000  mm,  Z =  100.000  mm,
			 W =  180.000 deg,  P =     .000 deg,  R =   90.000 deg
		};
	ROUTE:
		   P [A_1]{
		     GP1:
			 UF : 1, UT : 2,    CONFIG : 'N U T, 0, 0, 0',
			 X =  300.000  mm,  Y = -150.000  mm,  Z =  250.000  mm,
			 W =  180.000 deg,  P =     .000 deg,  R =   90.000 deg
		   };
		   P [BTM]{
		     GP1:
			 UF : 1, UT : 2,    CONFIG : 'N U T, 0, 0, 0',
			 X =  300.000  mm,  Y = -150.000  mm,  Z =  105.000  mm,
			 W =  180.000 deg,  P =     .000 deg,  R =   90.000 deg
		   };
/APPL
/MN
   1:  UFRAME_NUM=1 ;
   2:  UTOOL_NUM=2 ;
   3:J P[1] 50% FINE    ;
   4:  PALLETIZING-B_1 ;
   5:J PAL_1[A_1] 70% CNT50    ;
   6:L PAL_1[BTM] 100mm/sec FINE    ;
   7:  PALLETIZING-END_1 ;
   8:J P[1] 50% FINE    ;
/POS
P[1]{
   GP1:
	UF : 1, UT : 2,		CONFIG : 'N U T, 0, 0, 0',
	X =   250.000  mm,	Y =     0.000  mm,	Z =   400.000  mm,
	W =   180.000 deg,	P =     0.000 deg,	R =    90.000 deg
};
/END
