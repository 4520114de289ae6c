# The paper's Fig. 14: the grading curves of A, B and C (drpack's reconstructions; the paper's are a picture).
load 'scripts/paper/common.gp'
set title "Fig. 14: the gradings drpack requests (the paper's curves are a picture, not numbers)"
set xlabel 'size (mm)'
set ylabel 'percent passing by mass'
set logscale x
set xrange [1.4:13]
set xtics (1.5, 2, 3, 4, 5, 6, 8, 10, 12)
set yrange [0:100]
set key bottom right
plot data.'/grading_curve_A.dat' using 1:2 with linespoints pt 7 lw 2 lc 1 title 'A (2-8 mm)', \
     data.'/grading_curve_B.dat' using 1:2 with linespoints pt 5 lw 2 lc 2 title 'B (2-10 mm)', \
     data.'/grading_curve_C.dat' using 1:2 with linespoints pt 9 lw 2 lc 3 title 'C (1.5-12 mm)', \
     data.'/grading_curve_U153.dat' using 1:2 with lines dt 2 lc rgb '#777777' title 'U153 (the paper Fig. 2 case)'
