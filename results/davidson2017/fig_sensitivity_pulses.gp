# fig_sensitivity_pulses.gp, written by tremor: sensitivity to the input pulse width and shape
# Redraws fig_sensitivity_pulses.svg and fig_sensitivity_pulses.png from the data beside it (sensitivity_pulses.csv):
#   gnuplot fig_sensitivity_pulses.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1290,655 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_sensitivity_pulses.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1290,655 noenhanced font "Arial,10" background rgb "white"; set output "fig_sensitivity_pulses.png" }
  reset
  set multiplot
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "(a) triangle width"
  set xlabel "pulse width (ms)"
  set ylabel "summed fundamental (mrad/(N m))"
  set logscale y
  set format y "%g"
  set key at screen 0.05426, screen 0.2092 left top vertical maxrows 8 Left reverse font ",9" samplen 2 spacing 0.95
  set lmargin at screen 0.0542636
  set rmargin at screen 0.320413
  set bmargin at screen 0.374046
  set tmargin at screen 0.946565
  set tics font ",9"
  set mytics 10
  set offsets graph 0.04, graph 0.04, 0, 0
  plot "sensitivity_pulses.csv" every 7::0::35 using (column("width_s")*1000):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#E69F00" title "SFE", \
       "sensitivity_pulses.csv" every 7::1::36 using (column("width_s")*1000):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#56B4E9" title "SAA", \
       "sensitivity_pulses.csv" every 7::2::37 using (column("width_s")*1000):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#009E73" title "SIER", \
       "sensitivity_pulses.csv" every 7::3::38 using (column("width_s")*1000):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#0072B2" title "EFE", \
       "sensitivity_pulses.csv" every 7::4::39 using (column("width_s")*1000):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#D55E00" title "FPS", \
       "sensitivity_pulses.csv" every 7::5::40 using (column("width_s")*1000):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#CC79A7" title "WFE", \
       "sensitivity_pulses.csv" every 7::6::41 using (column("width_s")*1000):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#000000" title "WRUD"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "(b) pulse shape"
  set xrange [-0.3:6.3]
  set ylabel "summed fundamental (mrad/(N m))"
  set logscale y
  set format y "%g"
  set key at screen 0.3863, screen 0.2092 left top vertical maxrows 8 Left reverse font ",9" samplen 2 spacing 0.95
  set lmargin at screen 0.386305
  set rmargin at screen 0.652455
  set bmargin at screen 0.374046
  set tmargin at screen 0.946565
  set xtics font ",9" ("SFE" 0, "SAA" 1, "SIER" 2, "EFE" 3, "FPS" 4, "WFE" 5, "WRUD" 6)
  set ytics font ",9"
  set mytics 10
  plot "sensitivity_pulses.csv" using (stringcolumn("group") eq "shape" && column("pulse_index") == 6 ? column("dof_index") : NaN):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#1f77b4" title "triangle 110 ms", \
       "sensitivity_pulses.csv" using (stringcolumn("group") eq "shape" && column("pulse_index") == 7 ? column("dof_index") : NaN):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#ff7f0e" title "rectangle 20 ms", \
       "sensitivity_pulses.csv" using (stringcolumn("group") eq "shape" && column("pulse_index") == 8 ? column("dof_index") : NaN):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#2ca02c" title "squared_sine", \
       "sensitivity_pulses.csv" using (stringcolumn("group") eq "shape" && column("pulse_index") == 9 ? column("dof_index") : NaN):(column("fundamental_summed") > 0 ? column("fundamental_summed")*1000 : NaN) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb "#d62728" title "double_squared_sine"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "(c) harmonics: input and output"
  set xrange [-0.6:9.6]
  set ylabel "rms of harmonics 2-10 / fundamental"
  set logscale y
  set format y "%g"
  set key at screen 0.7183, screen 0.2092 left top vertical maxrows 8 Left reverse font ",9" samplen 2 spacing 0.95
  set lmargin at screen 0.718346
  set rmargin at screen 0.984496
  set bmargin at screen 0.374046
  set tmargin at screen 0.946565
  set xtics rotate by 40 right font ",8" ("triangle 50 ms" 0, "triangle 80 ms" 1, "triangle 110 ms" 2, "triangle 140 ms" 3, "triangle 170 ms" 4, "triangle 200 ms" 5, "triangle 110 ms" 6, "rectangle 20 ms" 7, "squared_sine" 8, "double_squared_sine" 9)
  set ytics font ",9"
  set mytics 10
  plot "sensitivity_pulses.csv" using (column("dof_index") == 0 && column("input_harmonic_ratio") > 1e-09 ? column("pulse_index") : NaN):(column("input_harmonic_ratio")) with points pt 5 ps 1.2 lc rgb "#000000" title "input", \
       "sensitivity_pulses.csv" using (column("dof_index") == 0 && column("output_harmonic_ratio") > 1e-09 ? column("pulse_index") : NaN):(column("output_harmonic_ratio")) with points pt 7 ps 0.7 lc rgb "#E69F00" title "SFE", \
       "sensitivity_pulses.csv" using (column("dof_index") == 1 && column("output_harmonic_ratio") > 1e-09 ? column("pulse_index") : NaN):(column("output_harmonic_ratio")) with points pt 7 ps 0.7 lc rgb "#56B4E9" title "SAA", \
       "sensitivity_pulses.csv" using (column("dof_index") == 2 && column("output_harmonic_ratio") > 1e-09 ? column("pulse_index") : NaN):(column("output_harmonic_ratio")) with points pt 7 ps 0.7 lc rgb "#009E73" title "SIER", \
       "sensitivity_pulses.csv" using (column("dof_index") == 3 && column("output_harmonic_ratio") > 1e-09 ? column("pulse_index") : NaN):(column("output_harmonic_ratio")) with points pt 7 ps 0.7 lc rgb "#0072B2" title "EFE", \
       "sensitivity_pulses.csv" using (column("dof_index") == 4 && column("output_harmonic_ratio") > 1e-09 ? column("pulse_index") : NaN):(column("output_harmonic_ratio")) with points pt 7 ps 0.7 lc rgb "#D55E00" title "FPS", \
       "sensitivity_pulses.csv" using (column("dof_index") == 5 && column("output_harmonic_ratio") > 1e-09 ? column("pulse_index") : NaN):(column("output_harmonic_ratio")) with points pt 7 ps 0.7 lc rgb "#CC79A7" title "WFE", \
       "sensitivity_pulses.csv" using (column("dof_index") == 6 && column("output_harmonic_ratio") > 1e-09 ? column("pulse_index") : NaN):(column("output_harmonic_ratio")) with points pt 7 ps 0.7 lc rgb "#000000" title "WRUD"
  unset multiplot
  set output
}
