# fig_sweep_weighted_stiffness.gp, written by tremor: weighted tremor ratio of added stiffness, where added x frequency, per scale
# Redraws fig_sweep_weighted_stiffness.svg and fig_sweep_weighted_stiffness.png from the data beside it (heat_weighted_stiffness_s1.csv, heat_weighted_stiffness_s2.csv, heat_weighted_stiffness_s3.csv):
#   gnuplot fig_sweep_weighted_stiffness.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1186,1020 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_sweep_weighted_stiffness.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1186,1020 noenhanced font "Arial,10" background rgb "white"; set output "fig_sweep_weighted_stiffness.png" }
  reset
  set multiplot layout 3,1 rowsfirst title "Added stiffness: tremor at FPS, WFE and WRUD with / without, per frequency" margins 0.07,0.9,0.06,0.93 spacing 0.05,0.07
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "0.25 × own K"
  set xrange [-0.5:16.5]
  set ylabel "added at"
  set yrange [6.5:-0.5]
  unset key
  set palette defined (0 "#fde725", 0.25 "#5ec962", 0.5 "#21918c", 0.75 "#3b528b", 1 "#440154")
  set grid noxtics noytics
  set border 15 lc rgb "#444444"
  set tics scale 0
  set logscale cb
  set format cb "%.3g"
  set cblabel "tremor with / without (log scale)"
  set xtics rotate by -45 left
  set palette defined (0 "#2166ac", 0.17 "#67a9cf", 0.33 "#d1e5f0", 0.5 "#f7f7f7", 0.67 "#fddbc7", 0.83 "#ef8a62", 1 "#b2182b")
  set cbrange [0.5:2]
  set cbtics ("0.5" 0.5, "0.707" 0.70710678118654746, "1" 1, "1.41" 1.4142135623730951, "2" 2)
  set mcbtics default
  plot "heat_weighted_stiffness_s1.csv" matrix rowheaders columnheaders using 1:2:($3 > 0 ? $3 : NaN) with image notitle, \
       "heat_weighted_stiffness_s1.csv" matrix rowheaders columnheaders using 1:2:(($3 == $3) ? sprintf("%.3f", $3) : ""):((abs(log($3)) > 0.381231) ? 0xffffff : 0x111111) with labels tc rgb variable font ",8" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "1 × own K"
  set xrange [-0.5:16.5]
  set ylabel "added at"
  set yrange [6.5:-0.5]
  unset key
  set palette defined (0 "#fde725", 0.25 "#5ec962", 0.5 "#21918c", 0.75 "#3b528b", 1 "#440154")
  set grid noxtics noytics
  set border 15 lc rgb "#444444"
  set tics scale 0
  set logscale cb
  set format cb "%.3g"
  set cblabel "tremor with / without (log scale)"
  set xtics rotate by -45 left
  set palette defined (0 "#2166ac", 0.17 "#67a9cf", 0.33 "#d1e5f0", 0.5 "#f7f7f7", 0.67 "#fddbc7", 0.83 "#ef8a62", 1 "#b2182b")
  set cbrange [0.5:2]
  set cbtics ("0.5" 0.5, "0.707" 0.70710678118654746, "1" 1, "1.41" 1.4142135623730951, "2" 2)
  set mcbtics default
  plot "heat_weighted_stiffness_s2.csv" matrix rowheaders columnheaders using 1:2:($3 > 0 ? $3 : NaN) with image notitle, \
       "heat_weighted_stiffness_s2.csv" matrix rowheaders columnheaders using 1:2:(($3 == $3) ? sprintf("%.3f", $3) : ""):((abs(log($3)) > 0.381231) ? 0xffffff : 0x111111) with labels tc rgb variable font ",8" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "4 × own K"
  set xlabel "frequency (Hz)"
  set xrange [-0.5:16.5]
  set ylabel "added at"
  set yrange [6.5:-0.5]
  unset key
  set palette defined (0 "#fde725", 0.25 "#5ec962", 0.5 "#21918c", 0.75 "#3b528b", 1 "#440154")
  set grid noxtics noytics
  set border 15 lc rgb "#444444"
  set tics scale 0
  set logscale cb
  set format cb "%.3g"
  set cblabel "tremor with / without (log scale)"
  set xtics rotate by -45 left
  set palette defined (0 "#2166ac", 0.17 "#67a9cf", 0.33 "#d1e5f0", 0.5 "#f7f7f7", 0.67 "#fddbc7", 0.83 "#ef8a62", 1 "#b2182b")
  set cbrange [0.5:2]
  set cbtics ("0.5" 0.5, "0.707" 0.70710678118654746, "1" 1, "1.41" 1.4142135623730951, "2" 2)
  set mcbtics default
  plot "heat_weighted_stiffness_s3.csv" matrix rowheaders columnheaders using 1:2:($3 > 0 ? $3 : NaN) with image notitle, \
       "heat_weighted_stiffness_s3.csv" matrix rowheaders columnheaders using 1:2:(($3 == $3) ? sprintf("%.3f", $3) : ""):((abs(log($3)) > 0.381231) ? 0xffffff : 0x111111) with labels tc rgb variable font ",8" notitle
  unset multiplot
  set output
}
