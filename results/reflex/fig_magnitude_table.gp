# fig_magnitude_table.gp, written by tremor: magnitude table at the reference frequency
# Redraws fig_magnitude_table.svg and fig_magnitude_table.png from the data beside it (magnitude_table.csv, magnitude_row_means.csv, magnitude_column_means.csv):
#   gnuplot fig_magnitude_table.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1200,638 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_magnitude_table.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1200,638 noenhanced font "Arial,10" background rgb "white"; set output "fig_magnitude_table.png" }
  reset
  set multiplot
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [-0.5:14.5]
  set yrange [6.5:-0.5]
  unset key
  set palette defined (0 "#fde725", 0.25 "#5ec962", 0.5 "#21918c", 0.75 "#3b528b", 1 "#440154")
  set grid noxtics noytics
  set border 15 lc rgb "#444444"
  set tics scale 0
  set logscale cb
  set format cb "%.3g"
  set cblabel "mrad/a.u."
  set xtics rotate by -45 left
  set lmargin at screen 0.05833
  set rmargin at screen 0.7833
  set tmargin at screen 0.9373
  set bmargin at screen 0.3605
  unset xtics
  set colorbox user origin screen 0.9333, screen 0.3605 size screen 0.015, screen 0.5768
  set cbtics font ",9"
  set ytics font ",10"
  set label 1 "magnitude at 8 Hz (mrad/a.u.)" at screen 0.05833, screen 0.9687 left
  plot "magnitude_table.csv" matrix rowheaders columnheaders using 1:2:(($3*1000) > 0 ? ($3*1000) : NaN) with image notitle, \
       "magnitude_table.csv" matrix rowheaders columnheaders using 1:2:(sprintf("%.3g", ($3*1000))):(($3*1000) > 4.77383 ? 0xffffff : 0x111111) with labels tc rgb variable font ",9" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xlabel "row mean"
  set xrange [0:*]
  set yrange [6.5:-0.5]
  unset key
  array dof_colour[7] = [0xE69F00, 0x56B4E9, 0x009E73, 0x0072B2, 0xD55E00, 0xCC79A7, 0x000000]
  set lmargin at screen 0.8
  set rmargin at screen 0.9083
  set tmargin at screen 0.9373
  set bmargin at screen 0.3605
  set format y ""
  set ytics 1
  set grid noytics xtics
  set xtics 100 font ",8"
  set xtics format "%g"
  set style fill solid 0.85 noborder
  plot "magnitude_row_means.csv" using (0):($0):(0):(column("row_mean")*1000):($0-0.35):($0+0.35):(dof_colour[int($0) % |dof_colour| + 1]) with boxxyerror lc rgb variable notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [-0.5:14.5]
  set ylabel "column mean"
  set yrange [0:*]
  unset key
  array input_colour[15] = [0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x393b79, 0x637939, 0xe7ba52, 0x7b4173, 0x17a589]
  set lmargin at screen 0.05833
  set rmargin at screen 0.7833
  set tmargin at screen 0.337
  set bmargin at screen 0.1489
  set xtics rotate by -45 left font ",10" ("DELT1" 0, "DELT2" 1, "DELT3" 2, "PECM2" 3, "BIClong" 4, "BICshort" 5, "TRIlong" 6, "TRIlat" 7, "BRA" 8, "BRD" 9, "PT" 10, "FCR" 11, "FCU" 12, "ECR" 13, "ECU" 14)
  set grid noxtics ytics
  set ytics 125 font ",8"
  set format y "%g"
  set ylabel font ",9"
  set style fill solid 0.85 noborder
  plot "magnitude_column_means.csv" using ($0):(0):($0-0.35):($0+0.35):(0):(column("column_mean")*1000):(input_colour[int($0) % |input_colour| + 1]) with boxxyerror lc rgb variable notitle
  unset multiplot
  set output
}
