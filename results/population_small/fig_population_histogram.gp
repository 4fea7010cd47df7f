# fig_population_histogram.gp, written by tremor: histogram of the reduction over subjects
# Redraws fig_population_histogram.svg and fig_population_histogram.png from the data beside it (population_subjects.csv):
#   gnuplot fig_population_histogram.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1000,600 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_population_histogram.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1000,600 noenhanced font "Arial,10" background rgb "white"; set output "fig_population_histogram.png" }
  reset
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "Reduction of the objective over the subjects"
  set xlabel "reduction of the objective (%)"
  set ylabel "subjects (%)"
  set key top left
  bw = 1
  bin(x) = bw * floor(x / bw) + bw / 2
  set boxwidth bw * 0.9 absolute
  set style fill transparent solid 0.5 noborder
  set arrow from 0, graph 0 to 0, graph 1 nohead dt 2 lc rgb "#555555"
  plot 'population_subjects.csv' using (bin(column("reduction_orthosis@WFE_percent"))):(100.0 / 30) smooth frequency with boxes lc rgb "#56B4E9" title "orthosis@WFE (robust best)", \
       'population_subjects.csv' using (bin(column("reduction_orthosis@WRUD_percent"))):(100.0 / 30) smooth frequency with boxes lc rgb "#009E73" title "orthosis@WRUD (nominal best)"
  set output
}
