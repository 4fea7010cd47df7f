# fig_reflex.gp, written by tremor: open against closed reflex loop: summed |G| per DOF over 0-12 Hz
# Redraws fig_reflex.svg and fig_reflex.png from the data beside it (reflex_summed.csv):
#   gnuplot fig_reflex.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1000,740 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_reflex.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1000,740 noenhanced font "Arial,10" background rgb "white"; set output "fig_reflex.png" }
  reset
  set multiplot layout 2,3 rowsfirst title "Open against closed loop, tendon organs on: summed |G| per DOF" margins 0.08,0.98,0.16,0.93 spacing 0.05,0.12
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "EFE"
  set xlabel "frequency (Hz)"
  set xrange [0:12]
  set format x "%g"
  set ylabel "summed |G| (mrad/a.u.)"
  set format y "%g"
  unset key
  plot "reflex_summed.csv" using (column("frequency_hz")):(column("on 0 EFE")*1000) with lines lw 2 dt 1 lc rgb "#E69F00" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 25 EFE")*1000) with lines lw 2 dt 1 lc rgb "#56B4E9" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 50 EFE")*1000) with lines lw 2 dt 1 lc rgb "#009E73" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 75 EFE")*1000) with lines lw 2 dt 1 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FPS"
  set xlabel "frequency (Hz)"
  set xrange [0:12]
  set format x "%g"
  set ylabel "summed |G| (mrad/a.u.)"
  set format y "%g"
  unset key
  plot "reflex_summed.csv" using (column("frequency_hz")):(column("on 0 FPS")*1000) with lines lw 2 dt 1 lc rgb "#E69F00" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 25 FPS")*1000) with lines lw 2 dt 1 lc rgb "#56B4E9" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 50 FPS")*1000) with lines lw 2 dt 1 lc rgb "#009E73" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 75 FPS")*1000) with lines lw 2 dt 1 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WFE"
  set xlabel "frequency (Hz)"
  set xrange [0:12]
  set format x "%g"
  set ylabel "summed |G| (mrad/a.u.)"
  set format y "%g"
  unset key
  plot "reflex_summed.csv" using (column("frequency_hz")):(column("on 0 WFE")*1000) with lines lw 2 dt 1 lc rgb "#E69F00" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 25 WFE")*1000) with lines lw 2 dt 1 lc rgb "#56B4E9" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 50 WFE")*1000) with lines lw 2 dt 1 lc rgb "#009E73" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 75 WFE")*1000) with lines lw 2 dt 1 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WRUD"
  set xlabel "frequency (Hz)"
  set xrange [0:12]
  set format x "%g"
  set ylabel "summed |G| (mrad/a.u.)"
  set format y "%g"
  unset key
  plot "reflex_summed.csv" using (column("frequency_hz")):(column("on 0 WRUD")*1000) with lines lw 2 dt 1 lc rgb "#E69F00" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 25 WRUD")*1000) with lines lw 2 dt 1 lc rgb "#56B4E9" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 50 WRUD")*1000) with lines lw 2 dt 1 lc rgb "#009E73" notitle, \
       "reflex_summed.csv" using (column("frequency_hz")):(column("on 75 WRUD")*1000) with lines lw 2 dt 1 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [0:1]
  set yrange [0:1]
  set key inside center center horizontal Left reverse maxcols 2 samplen 2.5 spacing 1.1 width 1
  set lmargin at screen 0.05
  set rmargin at screen 0.95
  set bmargin at screen 0
  set tmargin at screen 0.08
  unset border
  unset tics
  unset grid
  plot NaN with lines lw 2 lc rgb "#E69F00" title "kP = 0 (tendon organs alone)", \
       NaN with lines lw 2 lc rgb "#56B4E9" title "25% of the margin (kP = 0.1389)", \
       NaN with lines lw 2 lc rgb "#009E73" title "50% of the margin (kP = 0.2779)", \
       NaN with lines lw 2 lc rgb "#0072B2" title "75% of the margin (kP = 0.4168)"
  unset multiplot
  set output
}
