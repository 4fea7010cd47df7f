# fig_objective.gp, written by tremor: the objective per frequency, baseline and designs
# Redraws fig_objective.svg and fig_objective.png from the data beside it (objective_per_frequency.csv):
#   gnuplot fig_objective.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1000,480 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_objective.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1000,480 noenhanced font "Arial,10" background rgb "white"; set output "fig_objective.png" }
  reset
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "Objective at each of its frequencies"
  set xlabel "frequency (Hz)"
  set ylabel "J(w) (deg)"
  set yrange [0:*]
  set key outside right
  plot "objective_per_frequency.csv" using (column("frequency_hz")):(column("baseline")) with linespoints pt 7 ps 0.6 lw 2.5 dt 1 lc rgb "#999999" title "baseline", \
       "objective_per_frequency.csv" using (column("frequency_hz")):(column("design_1")) with linespoints pt 7 ps 0.6 lw 1.5 dt 1 lc rgb "#E69F00" title "all interventions", \
       "objective_per_frequency.csv" using (column("frequency_hz")):(column("design_2")) with linespoints pt 7 ps 0.6 lw 1.5 dt 1 lc rgb "#56B4E9" title "joint_impedance@WFE alone", \
       "objective_per_frequency.csv" using (column("frequency_hz")):(column("design_3")) with linespoints pt 7 ps 0.6 lw 1.5 dt 1 lc rgb "#009E73" title "point_mass@hand alone", \
       "objective_per_frequency.csv" using (column("frequency_hz")):(column("design_4")) with linespoints pt 7 ps 0.6 lw 1.5 dt 1 lc rgb "#0072B2" title "muscle_gain@FCU alone"
  set output
}
