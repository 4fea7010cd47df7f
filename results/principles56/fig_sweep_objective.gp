# fig_sweep_objective.gp, written by tremor: objective ratio of every kind, place and scale
# Redraws fig_sweep_objective.svg and fig_sweep_objective.png from the data beside it (heat_objective.csv):
#   gnuplot fig_sweep_objective.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 980,596 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_sweep_objective.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 980,596 noenhanced font "Arial,10" background rgb "white"; set output "fig_sweep_objective.png" }
  reset
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "Objective with / without: red = tremor increases, blue = decreases"
  set xlabel "kind and amount (multiple of the DOF's own diagonal value)"
  set xrange [-0.5:8.5]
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
  set cbrange [0.66666666666666663:1.5]
  set cbtics ("0.667" 0.66666666666666663, "0.816" 0.81649658092772615, "1" 1, "1.22" 1.2247448713915889, "1.5" 1.5)
  set mcbtics default
  set lmargin 9
  set rmargin 14
  set bmargin 8
  plot "heat_objective.csv" matrix rowheaders columnheaders using 1:2:($3 > 0 ? $3 : NaN) with image notitle, \
       "heat_objective.csv" matrix rowheaders columnheaders using 1:2:(($3 == $3) ? sprintf("%.3f", $3) : ""):((abs(log($3)) > 0.223006) ? 0xffffff : 0x111111) with labels tc rgb variable font ",8" notitle
  set output
}
