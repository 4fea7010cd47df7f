# fig_sensitivity_variants.gp, written by tremor: sensitivity of the summed magnitude per DOF to model variants
# Redraws fig_sensitivity_variants.svg and fig_sensitivity_variants.png from the data beside it (sensitivity_variants.csv):
#   gnuplot fig_sensitivity_variants.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 640,625 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_sensitivity_variants.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 640,625 noenhanced font "Arial,10" background rgb "white"; set output "fig_sensitivity_variants.png" }
  reset
  set multiplot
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
  set key at screen 0.1172, screen 0.3152 left top vertical maxcols 1 Left reverse font ",9" samplen 2.5 spacing 0.95
  set lmargin at screen 0.117188
  set rmargin at screen 0.96875
  set bmargin at screen 0.376
  set tmargin at screen 0.944
  set xtics font ",9" ("SFE" 0, "SAA" 1, "SIER" 2, "EFE" 3, "FPS" 4, "WFE" 5, "WRUD" 6)
  set ytics font ",9"
  set mytics 10
  plot "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "default" && stringcolumn("label") eq "default" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 2.5 dt 2 pt 5 ps 0.7 lc rgb "#000000" title "default", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "lab posture 1" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#1f77b4" title "lab posture 1", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "lab posture 2 (hand in front of mouth)" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#ff7f0e" title "lab posture 2 (hand in front of mouth)", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "lab posture 3 (hand in front of abdomen)" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#2ca02c" title "lab posture 3 (hand in front of abdomen)", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "lab posture 4 (arm somewhat outstretched)" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#d62728" title "lab posture 4 (arm somewhat outstretched)", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "averaged posture 1" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#9467bd" title "averaged posture 1", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "averaged posture 2" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#8c564b" title "averaged posture 2", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "averaged posture 3" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#e377c2" title "averaged posture 3", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "averaged posture 4" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#7f7f7f" title "averaged posture 4", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "averaged posture 5" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#bcbd22" title "averaged posture 5", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "averaged posture 6" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#17becf" title "averaged posture 6", \
       "sensitivity_variants.csv" using (column("dof_index")):(stringcolumn("group") eq "postures" && stringcolumn("label") eq "averaged posture 7" && column("summed_magnitude") > 0 ? column("summed_magnitude")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#393b79" title "averaged posture 7"
  unset multiplot
  set output
}
