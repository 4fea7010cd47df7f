# fig_tremor_band_mean.gp, written by tremor: band-mean tremor per DOF, baseline and each design
# Redraws fig_tremor_band_mean.svg and fig_tremor_band_mean.png from the data beside it (tremor_band_mean.csv):
#   gnuplot fig_tremor_band_mean.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1000,560 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_tremor_band_mean.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1000,560 noenhanced font "Arial,10" background rgb "white"; set output "fig_tremor_band_mean.png" }
  reset
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "Tremor per DOF, mean over 2–12 Hz (41 frequencies)"
  set ylabel "band-mean tremor (deg, peak)"
  set yrange [0:*]
  set key top left
  set style data histograms
  set style histogram clustered gap 1
  set style fill solid 0.85 border rgb "#333333"
  set boxwidth 0.8
  set xtics rotate by -30 left nomirror
  set grid noxtics ytics
  plot "tremor_band_mean.csv" using (column("baseline")):xticlabels(stringcolumn("dof")) lc rgb "#999999" title "baseline", \
       "" using (column("design_1")) lc rgb "#E69F00" title "all interventions", \
       "" using (column("design_2")) lc rgb "#56B4E9" title "viscoelastic_link@forearm 0.200 m + (0, 0, 0.03) m to hand 0.050 m + (0, 0, 0.03) m alone", \
       "" using (column("design_3")) lc rgb "#009E73" title "attached_mass@forearm 0.200 m alone", \
       "" using (column("design_4")) lc rgb "#0072B2" title "attached_mass@hand 0.050 m alone"
  set output
}
