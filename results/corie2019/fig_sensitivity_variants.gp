# fig_sensitivity_variants.gp, written by tremor: sensitivity of the summed magnitude per DOF to model variants
# Redraws fig_sensitivity_variants.svg and fig_sensitivity_variants.png from the data beside it (sensitivity_variants.csv):
#   gnuplot fig_sensitivity_variants.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1290,550 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_sensitivity_variants.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1290,550 noenhanced font "Arial,10" background rgb "white"; set output "fig_sensitivity_variants.png" }
  reset
  set multiplot
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "time constants"
  set xrange [-0.3:6.3]
  set ylabel "summed magnitude (mrad/a.u.)"
  set logscale y
  set format y "%g"
  set key at screen 0.05814, screen 0.2218 left top vertical maxcols 1 Left reverse font ",9" samplen 2.5 spacing 0.95
  set lmargin at screen 0.0581395
  set rmargin at screen 0.322997
  set bmargin at screen 0.290909
  set tmargin at screen 0.936364
  set xtics font ",9" ("SFE" 0, "SAA" 1, "SIER" 2, "EFE" 3, "FPS" 4, "WFE" 5, "WRUD" 6)
  set ytics font ",9"
  set mytics 10
  plot "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "default" && stringcolumn("label") eq "default" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 2.5 dt 2 pt 5 ps 0.7 lc rgb "#000000" title "default", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "time constants" && stringcolumn("label") eq "t1 = 15 ms; t2 = 40 ms" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#1f77b4" title "t1 = 15 ms, t2 = 40 ms", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "time constants" && stringcolumn("label") eq "t1 = 15 ms; t2 = 80 ms" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#ff7f0e" title "t1 = 15 ms, t2 = 80 ms", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "time constants" && stringcolumn("label") eq "t1 = 30 ms; t2 = 40 ms" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#2ca02c" title "t1 = 30 ms, t2 = 40 ms", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "time constants" && stringcolumn("label") eq "t1 = 30 ms; t2 = 80 ms" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#d62728" title "t1 = 30 ms, t2 = 80 ms"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "impedance scaled"
  set xrange [-0.3:6.3]
  set ylabel "summed magnitude (mrad/a.u.)"
  set logscale y
  set format y "%g"
  set key at screen 0.3889, screen 0.2218 left top vertical maxcols 1 Left reverse font ",9" samplen 2.5 spacing 0.95
  set lmargin at screen 0.388889
  set rmargin at screen 0.653747
  set bmargin at screen 0.290909
  set tmargin at screen 0.936364
  set xtics font ",9" ("SFE" 0, "SAA" 1, "SIER" 2, "EFE" 3, "FPS" 4, "WFE" 5, "WRUD" 6)
  set ytics font ",9"
  set mytics 10
  plot "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "default" && stringcolumn("label") eq "default" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 2.5 dt 2 pt 5 ps 0.7 lc rgb "#000000" title "default", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "impedance scaled" && stringcolumn("label") eq "I x 0.50" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#1f77b4" title "I x 0.50", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "impedance scaled" && stringcolumn("label") eq "D x 0.50" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#ff7f0e" title "D x 0.50", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "impedance scaled" && stringcolumn("label") eq "K x 0.50" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#2ca02c" title "K x 0.50", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "impedance scaled" && stringcolumn("label") eq "I x 2.00" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#d62728" title "I x 2.00", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "impedance scaled" && stringcolumn("label") eq "D x 2.00" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#9467bd" title "D x 2.00", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "impedance scaled" && stringcolumn("label") eq "K x 2.00" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#8c564b" title "K x 2.00"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "postures"
  set xrange [-0.3:6.3]
  set ylabel "summed magnitude (mrad/a.u.)"
  set logscale y
  set format y "%g"
  set key at screen 0.7196, screen 0.2218 left top vertical maxcols 1 Left reverse font ",9" samplen 2.5 spacing 0.95
  set lmargin at screen 0.719638
  set rmargin at screen 0.984496
  set bmargin at screen 0.290909
  set tmargin at screen 0.936364
  set xtics font ",9" ("SFE" 0, "SAA" 1, "SIER" 2, "EFE" 3, "FPS" 4, "WFE" 5, "WRUD" 6)
  set ytics font ",9"
  set mytics 10
  plot "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "default" && stringcolumn("label") eq "default" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 2.5 dt 2 pt 5 ps 0.7 lc rgb "#000000" title "default", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "lab posture 2 (hand in front of mouth)" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#1f77b4" title "lab posture 2 (hand in front of mouth)", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "lab posture 3 (hand in front of abdomen)" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#ff7f0e" title "lab posture 3 (hand in front of abdomen)", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "lab posture 4 (arm somewhat outstretched)" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#2ca02c" title "lab posture 4 (arm somewhat outstretched)"
  unset multiplot
  set output
}
