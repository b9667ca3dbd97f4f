NAME q
OBJSENSE MAXIMIZE
ROWS
 N obj
 G c
COLUMNS
 a obj 1 c 1
 b obj 1 c 1
RHS
 RHS c 1
BOUNDS
 MI BND a
 PL BND b
 FX BND b 3
QMATRIX
 a a 2
 a b 1
 b a 1
ENDATA
