# fig_reduction.gp, written by tremor: reduction of the objective per placement
# Redraws fig_reduction.svg and fig_reduction.png from the data beside it (reduction.csv):
#   gnuplot fig_reduction.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1100,600 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_reduction.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1100,600 noenhanced font "Arial,10" background rgb "white"; set output "fig_reduction.png" }
  reset
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "Tremor reduction per placement (best 25)"
  set ylabel "reduction of the objective (%)"
  set yrange [0:*]
  unset key
  set style data histograms
  set style histogram clustered gap 1
  set style fill solid 0.85 border rgb "#333333"
  set boxwidth 0.8
  set xtics rotate by -30 left nomirror
  set grid noxtics ytics
  set xtics rotate by -60 left font ",8"
  set bmargin 12
  plot "reduction.csv" using (column("reduction_percent")):xticlabels(stringcolumn("placement")) lc rgb "#56B4E9" title "tremor reduction (%)"
  set output
}
