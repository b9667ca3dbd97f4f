* every section and bound type the reader supports
NAME tiny
OBJSENSE
    MAX
ROWS
 N cost
 E e1
 L l1
 G g1
 G r1
COLUMNS
 x cost 1 e1 2
 x l1 -1.5
 MARKER0 'MARKER' 'INTORG'
 y cost 3 g1 1
 z r1 4 l1 1
 MARKER1 'MARKER' 'INTEND'
 w cost -2 r1 1
RHS
 RHS cost 2.5 e1 1
 RHS l1 10 g1 -3
 RHS r1 1
RANGES
 RNG r1 4 e1 -1
BOUNDS
 UP BND x 4
 LO BND x -1
 BV BND y
 LI BND z -2
 UI BND z 7
 FR BND w
QUADOBJ
 x x 2
 x w 0.5
 w w 1
ENDATA
