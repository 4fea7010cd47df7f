# fig_population_fan.gp, written by tremor: population fan: tremor without and with the robust best design
# Redraws fig_population_fan.svg and fig_population_fan.png from the data beside it (population_fan.csv):
#   gnuplot fig_population_fan.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1000,600 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_population_fan.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1000,600 noenhanced font "Arial,10" background rgb "white"; set output "fig_population_fan.png" }
  reset
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "Tremor over 30 virtual subjects: median and 10-90% band"
  set xlabel "frequency (Hz)"
  set ylabel "distal tremor, weighted sum of FPS, WFE, WRUD (deg, peak)"
  set key top right
  plot 'population_fan.csv' using 1:(column("without_p10")):(column("without_p90")) with filledcurves fs transparent solid 0.25 noborder lc rgb "#999999" title "without: 10-90%", \
       'population_fan.csv' using 1:(column("with_p10")):(column("with_p90")) with filledcurves fs transparent solid 0.3 noborder lc rgb "#56B4E9" title "with orthosis@WFE: 10-90%", \
       "population_fan.csv" using (column("frequency_hz")):(column("without_median")) with lines lw 2 dt 2 lc rgb "#999999" title "without: median", \
       "population_fan.csv" using (column("frequency_hz")):(column("with_median")) with lines lw 2 dt 1 lc rgb "#56B4E9" title "with: median"
  set output
}
