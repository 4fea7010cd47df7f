# fig_time_domain.gp, written by tremor: time-domain progression of WFE
# Redraws fig_time_domain.svg and fig_time_domain.png from the data beside it (time_domain.csv):
#   gnuplot fig_time_domain.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 900,970 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_time_domain.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 900,970 noenhanced font "Arial,10" background rgb "white"; set output "fig_time_domain.png" }
  reset
  set multiplot layout 8,1 rowsfirst margins 0.11,0.97,0.056701,0.958763 spacing 0.05,0.014433
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "torque at WFE: triangular pulses 110 ms wide at 5 Hz; torque at every DOF"
  set xrange [0:3]
  set format x ""
  set ylabel "torque (N m)"
  set key horizontal at graph 1, graph 1.0 right bottom Left reverse font ",9" samplen 1.5 spacing 0.8
  set ytics font ",9"
  set ylabel offset 1,0
  set xzeroaxis lc rgb "#aaaaaa"
  set autoscale yfix
  set offsets 0,0,graph 0.08,graph 0.08
  plot "time_domain.csv" using (column("time_s")):(column("torque_SFE_Nm")) with lines lw 1.2 dt 1 lc rgb "#E69F00" title "SFE", \
       "time_domain.csv" using (column("time_s")):(column("torque_SAA_Nm")) with lines lw 1.2 dt 1 lc rgb "#56B4E9" title "SAA", \
       "time_domain.csv" using (column("time_s")):(column("torque_SIER_Nm")) with lines lw 1.2 dt 1 lc rgb "#009E73" title "SIER", \
       "time_domain.csv" using (column("time_s")):(column("torque_EFE_Nm")) with lines lw 1.2 dt 1 lc rgb "#0072B2" title "EFE", \
       "time_domain.csv" using (column("time_s")):(column("torque_FPS_Nm")) with lines lw 1.2 dt 1 lc rgb "#D55E00" title "FPS", \
       "time_domain.csv" using (column("time_s")):(column("torque_WFE_Nm")) with lines lw 1.2 dt 1 lc rgb "#CC79A7" title "WFE", \
       "time_domain.csv" using (column("time_s")):(column("torque_WRUD_Nm")) with lines lw 1.2 dt 1 lc rgb "#000000" title "WRUD"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [0:3]
  set format x ""
  set ylabel "SFE (mrad)"
  unset key
  set ytics font ",9"
  set ylabel offset 1,0
  set xzeroaxis lc rgb "#aaaaaa"
  set autoscale yfix
  set offsets 0,0,graph 0.08,graph 0.08
  set object 1 rect from 2.801, graph 0 to 3, graph 1 fc rgb "#eeeeee" fs solid 1.0 noborder behind
  plot "time_domain.csv" using (column("time_s")):(column("q_SFE_rad")*1000) with lines lw 1.4 dt 1 lc rgb "#E69F00" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [0:3]
  set format x ""
  set ylabel "SAA (mrad)"
  unset key
  set ytics font ",9"
  set ylabel offset 1,0
  set xzeroaxis lc rgb "#aaaaaa"
  set autoscale yfix
  set offsets 0,0,graph 0.08,graph 0.08
  set object 1 rect from 2.801, graph 0 to 3, graph 1 fc rgb "#eeeeee" fs solid 1.0 noborder behind
  plot "time_domain.csv" using (column("time_s")):(column("q_SAA_rad")*1000) with lines lw 1.4 dt 1 lc rgb "#56B4E9" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [0:3]
  set format x ""
  set ylabel "SIER (mrad)"
  unset key
  set ytics font ",9"
  set ylabel offset 1,0
  set xzeroaxis lc rgb "#aaaaaa"
  set autoscale yfix
  set offsets 0,0,graph 0.08,graph 0.08
  set object 1 rect from 2.801, graph 0 to 3, graph 1 fc rgb "#eeeeee" fs solid 1.0 noborder behind
  plot "time_domain.csv" using (column("time_s")):(column("q_SIER_rad")*1000) with lines lw 1.4 dt 1 lc rgb "#009E73" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [0:3]
  set format x ""
  set ylabel "EFE (mrad)"
  unset key
  set ytics font ",9"
  set ylabel offset 1,0
  set xzeroaxis lc rgb "#aaaaaa"
  set autoscale yfix
  set offsets 0,0,graph 0.08,graph 0.08
  set object 1 rect from 2.801, graph 0 to 3, graph 1 fc rgb "#eeeeee" fs solid 1.0 noborder behind
  plot "time_domain.csv" using (column("time_s")):(column("q_EFE_rad")*1000) with lines lw 1.4 dt 1 lc rgb "#0072B2" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [0:3]
  set format x ""
  set ylabel "FPS (mrad)"
  unset key
  set ytics font ",9"
  set ylabel offset 1,0
  set xzeroaxis lc rgb "#aaaaaa"
  set autoscale yfix
  set offsets 0,0,graph 0.08,graph 0.08
  set object 1 rect from 2.801, graph 0 to 3, graph 1 fc rgb "#eeeeee" fs solid 1.0 noborder behind
  plot "time_domain.csv" using (column("time_s")):(column("q_FPS_rad")*1000) with lines lw 1.4 dt 1 lc rgb "#D55E00" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [0:3]
  set format x ""
  set ylabel "WFE (mrad)"
  unset key
  set ytics font ",9"
  set ylabel offset 1,0
  set xzeroaxis lc rgb "#aaaaaa"
  set autoscale yfix
  set offsets 0,0,graph 0.08,graph 0.08
  set object 1 rect from 2.801, graph 0 to 3, graph 1 fc rgb "#eeeeee" fs solid 1.0 noborder behind
  plot "time_domain.csv" using (column("time_s")):(column("q_WFE_rad")*1000) with lines lw 1.4 dt 1 lc rgb "#CC79A7" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xlabel "time (s)"
  set xrange [0:3]
  set ylabel "WRUD (mrad)"
  unset key
  set ytics font ",9"
  set ylabel offset 1,0
  set xzeroaxis lc rgb "#aaaaaa"
  set autoscale yfix
  set offsets 0,0,graph 0.08,graph 0.08
  set object 1 rect from 2.801, graph 0 to 3, graph 1 fc rgb "#eeeeee" fs solid 1.0 noborder behind
  plot "time_domain.csv" using (column("time_s")):(column("q_WRUD_rad")*1000) with lines lw 1.4 dt 1 lc rgb "#000000" notitle
  unset multiplot
  set output
}
