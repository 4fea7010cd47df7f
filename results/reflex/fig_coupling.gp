# fig_coupling.gp, written by tremor: coupling analysis
# Redraws fig_coupling.svg and fig_coupling.png from the data beside it (coupling.csv):
#   gnuplot fig_coupling.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1150,560 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_coupling.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1150,560 noenhanced font "Arial,10" background rgb "white"; set output "fig_coupling.png" }
  reset
  set multiplot layout 1,2 rowsfirst margins 0.08,0.98,0.12,0.92 spacing 0.09,0.08
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "(a) inertial coupling alone against geometric coupling (moment arms) alone"
  set xlabel "I diagonal (coupling by geometry) (mrad/a.u.)"
  set logscale x
  set xrange [1e-05:1000]
  set format x "%g"
  set ylabel "M quasi-diagonal (coupling by inertia) (mrad/a.u.)"
  set logscale y
  set yrange [1e-05:1000]
  set format y "%g"
  set key top left font ",9" samplen 1 spacing 0.9 box opaque
  set size ratio -1
  set tics font ",9"
  set title font ",10"
  plot x with lines dt 2 lw 1.2 lc rgb "#777777" title "y = x", \
       "coupling.csv" using (stringcolumn("dof") eq "SFE" ? (column("geometry_only") > 0 ? column("geometry_only")*1000 : NaN) : NaN):(column("inertia_only") > 0 ? column("inertia_only")*1000 : NaN) with points pt 7 ps 0.8 lc rgb "#E69F00" title "SFE", \
       "coupling.csv" using (stringcolumn("dof") eq "SAA" ? (column("geometry_only") > 0 ? column("geometry_only")*1000 : NaN) : NaN):(column("inertia_only") > 0 ? column("inertia_only")*1000 : NaN) with points pt 7 ps 0.8 lc rgb "#56B4E9" title "SAA", \
       "coupling.csv" using (stringcolumn("dof") eq "SIER" ? (column("geometry_only") > 0 ? column("geometry_only")*1000 : NaN) : NaN):(column("inertia_only") > 0 ? column("inertia_only")*1000 : NaN) with points pt 7 ps 0.8 lc rgb "#009E73" title "SIER", \
       "coupling.csv" using (stringcolumn("dof") eq "EFE" ? (column("geometry_only") > 0 ? column("geometry_only")*1000 : NaN) : NaN):(column("inertia_only") > 0 ? column("inertia_only")*1000 : NaN) with points pt 7 ps 0.8 lc rgb "#0072B2" title "EFE", \
       "coupling.csv" using (stringcolumn("dof") eq "FPS" ? (column("geometry_only") > 0 ? column("geometry_only")*1000 : NaN) : NaN):(column("inertia_only") > 0 ? column("inertia_only")*1000 : NaN) with points pt 7 ps 0.8 lc rgb "#D55E00" title "FPS", \
       "coupling.csv" using (stringcolumn("dof") eq "WFE" ? (column("geometry_only") > 0 ? column("geometry_only")*1000 : NaN) : NaN):(column("inertia_only") > 0 ? column("inertia_only")*1000 : NaN) with points pt 7 ps 0.8 lc rgb "#CC79A7" title "WFE", \
       "coupling.csv" using (stringcolumn("dof") eq "WRUD" ? (column("geometry_only") > 0 ? column("geometry_only")*1000 : NaN) : NaN):(column("inertia_only") > 0 ? column("inertia_only")*1000 : NaN) with points pt 7 ps 0.8 lc rgb "#000000" title "WRUD"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "(b) reduced models against the default"
  set xlabel "default model (mrad/a.u.)"
  set logscale x
  set xrange [1e-05:1000]
  set format x "%g"
  set ylabel "reduced model (mrad/a.u.)"
  set logscale y
  set yrange [1e-05:1000]
  set format y "%g"
  set key top left font ",9" samplen 1 spacing 0.9 box opaque
  set size ratio -1
  set tics font ",9"
  set title font ",10"
  plot x with lines dt 2 lw 1.2 lc rgb "#777777" title "y = x", \
       "coupling.csv" using (column("default") > 0 ? column("default")*1000 : NaN):(column("geometry_only") > 0 ? column("geometry_only")*1000 : NaN) with points pt 6 ps 0.9 lw 1.2 lc rgb "#0072B2" title "I diagonal (coupling by geometry)", \
       "coupling.csv" using (column("default") > 0 ? column("default")*1000 : NaN):(column("inertia_only") > 0 ? column("inertia_only")*1000 : NaN) with points pt 9 ps 0.9 lc rgb "#D55E00" title "M quasi-diagonal (coupling by inertia)"
  unset multiplot
  set output
}
