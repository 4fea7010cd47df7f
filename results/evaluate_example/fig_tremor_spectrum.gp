# fig_tremor_spectrum.gp, written by tremor: tremor against frequency at each DOF, baseline and designs
# Redraws fig_tremor_spectrum.svg and fig_tremor_spectrum.png from the data beside it (tremor_spectrum.csv):
#   gnuplot fig_tremor_spectrum.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1200,680 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_tremor_spectrum.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1200,680 noenhanced font "Arial,10" background rgb "white"; set output "fig_tremor_spectrum.png" }
  reset
  set multiplot layout 2,4 rowsfirst title "Tremor against frequency (deg, peak): baseline (grey) and designs" margins 0.08,0.98,0.1,0.9 spacing 0.05,0.12
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SFE"
  set xlabel "frequency (Hz)"
  set ylabel "tremor (deg, peak)"
  set logscale y
  set format y "%g"
  unset key
  plot "tremor_spectrum.csv" using (column("frequency_hz")):(column("baseline_SFE")) with lines lw 2.5 dt 1 lc rgb "#999999" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_1_SFE")) with lines lw 1.5 dt 1 lc rgb "#E69F00" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_2_SFE")) with lines lw 1.5 dt 2 lc rgb "#56B4E9" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_3_SFE")) with lines lw 1.5 dt 2 lc rgb "#009E73" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_4_SFE")) with lines lw 1.5 dt 2 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SAA"
  set xlabel "frequency (Hz)"
  set logscale y
  set format y "%g"
  unset key
  plot "tremor_spectrum.csv" using (column("frequency_hz")):(column("baseline_SAA")) with lines lw 2.5 dt 1 lc rgb "#999999" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_1_SAA")) with lines lw 1.5 dt 1 lc rgb "#E69F00" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_2_SAA")) with lines lw 1.5 dt 2 lc rgb "#56B4E9" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_3_SAA")) with lines lw 1.5 dt 2 lc rgb "#009E73" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_4_SAA")) with lines lw 1.5 dt 2 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SIER"
  set xlabel "frequency (Hz)"
  set logscale y
  set format y "%g"
  unset key
  plot "tremor_spectrum.csv" using (column("frequency_hz")):(column("baseline_SIER")) with lines lw 2.5 dt 1 lc rgb "#999999" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_1_SIER")) with lines lw 1.5 dt 1 lc rgb "#E69F00" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_2_SIER")) with lines lw 1.5 dt 2 lc rgb "#56B4E9" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_3_SIER")) with lines lw 1.5 dt 2 lc rgb "#009E73" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_4_SIER")) with lines lw 1.5 dt 2 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "EFE"
  set xlabel "frequency (Hz)"
  set logscale y
  set format y "%g"
  unset key
  plot "tremor_spectrum.csv" using (column("frequency_hz")):(column("baseline_EFE")) with lines lw 2.5 dt 1 lc rgb "#999999" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_1_EFE")) with lines lw 1.5 dt 1 lc rgb "#E69F00" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_2_EFE")) with lines lw 1.5 dt 2 lc rgb "#56B4E9" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_3_EFE")) with lines lw 1.5 dt 2 lc rgb "#009E73" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_4_EFE")) with lines lw 1.5 dt 2 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FPS"
  set xlabel "frequency (Hz)"
  set ylabel "tremor (deg, peak)"
  set logscale y
  set format y "%g"
  unset key
  plot "tremor_spectrum.csv" using (column("frequency_hz")):(column("baseline_FPS")) with lines lw 2.5 dt 1 lc rgb "#999999" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_1_FPS")) with lines lw 1.5 dt 1 lc rgb "#E69F00" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_2_FPS")) with lines lw 1.5 dt 2 lc rgb "#56B4E9" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_3_FPS")) with lines lw 1.5 dt 2 lc rgb "#009E73" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_4_FPS")) with lines lw 1.5 dt 2 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WFE"
  set xlabel "frequency (Hz)"
  set logscale y
  set format y "%g"
  unset key
  plot "tremor_spectrum.csv" using (column("frequency_hz")):(column("baseline_WFE")) with lines lw 2.5 dt 1 lc rgb "#999999" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_1_WFE")) with lines lw 1.5 dt 1 lc rgb "#E69F00" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_2_WFE")) with lines lw 1.5 dt 2 lc rgb "#56B4E9" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_3_WFE")) with lines lw 1.5 dt 2 lc rgb "#009E73" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_4_WFE")) with lines lw 1.5 dt 2 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WRUD"
  set xlabel "frequency (Hz)"
  set logscale y
  set format y "%g"
  unset key
  plot "tremor_spectrum.csv" using (column("frequency_hz")):(column("baseline_WRUD")) with lines lw 2.5 dt 1 lc rgb "#999999" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_1_WRUD")) with lines lw 1.5 dt 1 lc rgb "#E69F00" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_2_WRUD")) with lines lw 1.5 dt 2 lc rgb "#56B4E9" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_3_WRUD")) with lines lw 1.5 dt 2 lc rgb "#009E73" notitle, \
       "tremor_spectrum.csv" using (column("frequency_hz")):(column("design_4_WRUD")) with lines lw 1.5 dt 2 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set key center center
  unset border
  unset tics
  unset grid
  set xrange [0:1]
  set yrange [0:1]
  plot NaN with lines lw 2.5 lc rgb "#999999" title "baseline", \
       NaN with lines lw 1.5 dt 1 lc rgb "#E69F00" title "all interventions", \
       NaN with lines lw 1.5 dt 2 lc rgb "#56B4E9" title "joint_impedance@WFE alone", \
       NaN with lines lw 1.5 dt 2 lc rgb "#009E73" title "point_mass@hand alone", \
       NaN with lines lw 1.5 dt 2 lc rgb "#0072B2" title "muscle_gain@FCU alone"
  unset multiplot
  set output
}
