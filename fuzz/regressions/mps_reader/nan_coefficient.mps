NAME t
ROWS
 N obj
 G r
COLUMNS
 x obj 1 r nan
RHS
 RHS r 1
ENDATA
