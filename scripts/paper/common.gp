# Loaded by every scripts/paper/fig*.gp: the terminal, the output and the numbers tables.py wrote.
# make.sh sets out (the PNG to write), nums (the numbers, gnuplot assignments) and data (docs/data/paper).
set terminal pngcairo size 860,580 font 'sans,11' noenhanced
set output out
load nums
set grid
set key box opaque
have(f) = system("test -f '".data."/".f."' && echo 1 || echo 0") eq "1"
