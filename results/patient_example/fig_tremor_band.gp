# fig_tremor_band.gp, written by tremor: baseline vs best tremor per DOF
# Redraws fig_tremor_band.svg and fig_tremor_band.png from the data beside it (tremor_band.csv):
#   gnuplot fig_tremor_band.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1200,660 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_tremor_band.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1200,660 noenhanced font "Arial,10" background rgb "white"; set output "fig_tremor_band.png" }
  reset
  set multiplot layout 2,4 rowsfirst title "Tremor per DOF across the band: baseline (dashed) and best placement (solid)" margins 0.08,0.98,0.09,0.88 spacing 0.05,0.16
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SFE"
  set xlabel "frequency (Hz)"
  set ylabel "tremor (deg, peak)"
  unset key
  plot "tremor_band.csv" using (column("frequency_hz")):(column("baseline_SFE_deg")) with lines lw 1.5 dt 2 lc rgb "#E69F00" title "baseline", \
       "tremor_band.csv" using (column("frequency_hz")):(column("best_SFE_deg")) with lines lw 1.5 dt 1 lc rgb "#E69F00" title "best"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SAA"
  set xlabel "frequency (Hz)"
  unset key
  plot "tremor_band.csv" using (column("frequency_hz")):(column("baseline_SAA_deg")) with lines lw 1.5 dt 2 lc rgb "#56B4E9" title "baseline", \
       "tremor_band.csv" using (column("frequency_hz")):(column("best_SAA_deg")) with lines lw 1.5 dt 1 lc rgb "#56B4E9" title "best"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SIER"
  set xlabel "frequency (Hz)"
  unset key
  plot "tremor_band.csv" using (column("frequency_hz")):(column("baseline_SIER_deg")) with lines lw 1.5 dt 2 lc rgb "#009E73" title "baseline", \
       "tremor_band.csv" using (column("frequency_hz")):(column("best_SIER_deg")) with lines lw 1.5 dt 1 lc rgb "#009E73" title "best"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "EFE"
  set xlabel "frequency (Hz)"
  unset key
  plot "tremor_band.csv" using (column("frequency_hz")):(column("baseline_EFE_deg")) with lines lw 1.5 dt 2 lc rgb "#0072B2" title "baseline", \
       "tremor_band.csv" using (column("frequency_hz")):(column("best_EFE_deg")) with lines lw 1.5 dt 1 lc rgb "#0072B2" title "best"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FPS"
  set xlabel "frequency (Hz)"
  set ylabel "tremor (deg, peak)"
  unset key
  plot "tremor_band.csv" using (column("frequency_hz")):(column("baseline_FPS_deg")) with lines lw 1.5 dt 2 lc rgb "#D55E00" title "baseline", \
       "tremor_band.csv" using (column("frequency_hz")):(column("best_FPS_deg")) with lines lw 1.5 dt 1 lc rgb "#D55E00" title "best"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WFE"
  set xlabel "frequency (Hz)"
  unset key
  plot "tremor_band.csv" using (column("frequency_hz")):(column("baseline_WFE_deg")) with lines lw 1.5 dt 2 lc rgb "#CC79A7" title "baseline", \
       "tremor_band.csv" using (column("frequency_hz")):(column("best_WFE_deg")) with lines lw 1.5 dt 1 lc rgb "#CC79A7" title "best"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WRUD"
  set xlabel "frequency (Hz)"
  unset key
  plot "tremor_band.csv" using (column("frequency_hz")):(column("baseline_WRUD_deg")) with lines lw 1.5 dt 2 lc rgb "#000000" title "baseline", \
       "tremor_band.csv" using (column("frequency_hz")):(column("best_WRUD_deg")) with lines lw 1.5 dt 1 lc rgb "#000000" title "best"
  unset multiplot
  set output
}
