# fig_top_contributors.gp, written by tremor: largest tremor per input and largest contributor per DOF
# Redraws fig_top_contributors.svg and fig_top_contributors.png from the data beside it (top_dof_per_input.csv, top_input_per_dof.csv):
#   gnuplot fig_top_contributors.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1000,644 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_top_contributors.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1000,644 noenhanced font "Arial,10" background rgb "white"; set output "fig_top_contributors.png" }
  reset
  set multiplot
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "DOF with the largest tremor, per muscle"
  set xrange [3.875:12.125]
  set yrange [14.5:-0.5]
  set key at screen 0.815, screen 0.9534 left top vertical Left reverse font ",9" samplen 1.2 spacing 0.9 maxrows 15
  dof_colour(s) = (s eq "SFE") ? 0xE69F00 : (s eq "SAA") ? 0x56B4E9 : (s eq "SIER") ? 0x009E73 : (s eq "EFE") ? 0x0072B2 : (s eq "FPS") ? 0xD55E00 : (s eq "WFE") ? 0xCC79A7 : (s eq "WRUD") ? 0x000000 : 0xbbbbbb
  set lmargin at screen 0.095
  set rmargin at screen 0.8
  set tmargin at screen 0.9534
  set bmargin at screen 0.441
  set ytics font ",9" ("DELT1" 0, "DELT2" 1, "DELT3" 2, "PECM2" 3, "BIClong" 4, "BICshort" 5, "TRIlong" 6, "TRIlat" 7, "BRA" 8, "BRD" 9, "PT" 10, "FCR" 11, "FCU" 12, "ECR" 13, "ECU" 14)
  set grid noytics noxtics
  set border 15
  set style fill solid 1.0 noborder
  set tics font ",9"
  plot "top_dof_per_input.csv" using (column("frequency_hz")):(0):(0.125):(0.5):(dof_colour(stringcolumn(2))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(1):(0.125):(0.5):(dof_colour(stringcolumn(3))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(2):(0.125):(0.5):(dof_colour(stringcolumn(4))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(3):(0.125):(0.5):(dof_colour(stringcolumn(5))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(4):(0.125):(0.5):(dof_colour(stringcolumn(6))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(5):(0.125):(0.5):(dof_colour(stringcolumn(7))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(6):(0.125):(0.5):(dof_colour(stringcolumn(8))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(7):(0.125):(0.5):(dof_colour(stringcolumn(9))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(8):(0.125):(0.5):(dof_colour(stringcolumn(10))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(9):(0.125):(0.5):(dof_colour(stringcolumn(11))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(10):(0.125):(0.5):(dof_colour(stringcolumn(12))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(11):(0.125):(0.5):(dof_colour(stringcolumn(13))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(12):(0.125):(0.5):(dof_colour(stringcolumn(14))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(13):(0.125):(0.5):(dof_colour(stringcolumn(15))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(14):(0.125):(0.5):(dof_colour(stringcolumn(16))) with boxxyerror lc rgb variable notitle, \
       NaN with boxes fs solid 1.0 lc rgb "#E69F00" title "SFE", \
       NaN with boxes fs solid 1.0 lc rgb "#56B4E9" title "SAA", \
       NaN with boxes fs solid 1.0 lc rgb "#009E73" title "SIER", \
       NaN with boxes fs solid 1.0 lc rgb "#0072B2" title "EFE", \
       NaN with boxes fs solid 1.0 lc rgb "#D55E00" title "FPS", \
       NaN with boxes fs solid 1.0 lc rgb "#CC79A7" title "WFE", \
       NaN with boxes fs solid 1.0 lc rgb "#000000" title "WRUD"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "largest contributor, per DOF"
  set xlabel "frequency (Hz)"
  set xrange [3.875:12.125]
  set yrange [6.5:-0.5]
  set key at screen 0.815, screen 0.3245 left top vertical Left reverse font ",9" samplen 1.2 spacing 0.9 maxrows 8
  input_colour(s) = (s eq "DELT1") ? 0x1f77b4 : (s eq "DELT2") ? 0xff7f0e : (s eq "DELT3") ? 0x2ca02c : (s eq "PECM2") ? 0xd62728 : (s eq "BIClong") ? 0x9467bd : (s eq "BICshort") ? 0x8c564b : (s eq "TRIlong") ? 0xe377c2 : (s eq "TRIlat") ? 0x7f7f7f : (s eq "BRA") ? 0xbcbd22 : (s eq "BRD") ? 0x17becf : (s eq "PT") ? 0x393b79 : (s eq "FCR") ? 0x637939 : (s eq "FCU") ? 0xe7ba52 : (s eq "ECR") ? 0x7b4173 : (s eq "ECU") ? 0x17a589 : 0xbbbbbb
  set lmargin at screen 0.095
  set rmargin at screen 0.8
  set tmargin at screen 0.3245
  set bmargin at screen 0.0854
  set ytics font ",9" ("SFE" 0, "SAA" 1, "SIER" 2, "EFE" 3, "FPS" 4, "WFE" 5, "WRUD" 6)
  set grid noytics noxtics
  set border 15
  set style fill solid 1.0 noborder
  set tics font ",9"
  plot "top_input_per_dof.csv" using (column("frequency_hz")):(0):(0.125):(0.5):(input_colour(stringcolumn(2))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(1):(0.125):(0.5):(input_colour(stringcolumn(3))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(2):(0.125):(0.5):(input_colour(stringcolumn(4))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(3):(0.125):(0.5):(input_colour(stringcolumn(5))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(4):(0.125):(0.5):(input_colour(stringcolumn(6))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(5):(0.125):(0.5):(input_colour(stringcolumn(7))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(6):(0.125):(0.5):(input_colour(stringcolumn(8))) with boxxyerror lc rgb variable notitle, \
       NaN with boxes fs solid 1.0 lc rgb "#1f77b4" title "DELT1", \
       NaN with boxes fs solid 1.0 lc rgb "#ff7f0e" title "DELT2", \
       NaN with boxes fs solid 1.0 lc rgb "#2ca02c" title "DELT3", \
       NaN with boxes fs solid 1.0 lc rgb "#d62728" title "PECM2", \
       NaN with boxes fs solid 1.0 lc rgb "#9467bd" title "BIClong", \
       NaN with boxes fs solid 1.0 lc rgb "#8c564b" title "BICshort", \
       NaN with boxes fs solid 1.0 lc rgb "#e377c2" title "TRIlong", \
       NaN with boxes fs solid 1.0 lc rgb "#7f7f7f" title "TRIlat", \
       NaN with boxes fs solid 1.0 lc rgb "#bcbd22" title "BRA", \
       NaN with boxes fs solid 1.0 lc rgb "#17becf" title "BRD", \
       NaN with boxes fs solid 1.0 lc rgb "#393b79" title "PT", \
       NaN with boxes fs solid 1.0 lc rgb "#637939" title "FCR", \
       NaN with boxes fs solid 1.0 lc rgb "#e7ba52" title "FCU", \
       NaN with boxes fs solid 1.0 lc rgb "#7b4173" title "ECR", \
       NaN with boxes fs solid 1.0 lc rgb "#17a589" title "ECU"
  unset multiplot
  set output
}
