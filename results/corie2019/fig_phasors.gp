# fig_phasors.gp, written by tremor: phasors at the reference frequency
# Redraws fig_phasors.svg and fig_phasors.png from the data beside it (phasors.csv):
#   gnuplot fig_phasors.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1280,690 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_phasors.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1280,690 noenhanced font "Arial,10" background rgb "white"; set output "fig_phasors.png" }
  reset
  set multiplot layout 2,4 rowsfirst margins 0.0390625,0.988281,0.057971,0.963768 spacing 0.046875,0.0869565
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SFE (mrad/a.u.)"
  set xlabel "Re"
  set xrange [-15:15]
  set ylabel "Im"
  set yrange [-15:15]
  unset key
  array input_colour[15] = [0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x393b79, 0x637939, 0xe7ba52, 0x7b4173, 0x17a589]
  set size ratio -1
  set tics font ",8"
  set xtics 7.5
  set ytics 7.5
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("SFE_re_rad")*1000):(column("SFE_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("SFE_re_rad")*1000)*1.1):((column("SFE_im_rad")*1000)*1.1):((column("SFE_magnitude_rad")*1000) > 1.94496 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SAA (mrad/a.u.)"
  set xlabel "Re"
  set xrange [-50:50]
  set ylabel "Im"
  set yrange [-50:50]
  unset key
  array input_colour[15] = [0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x393b79, 0x637939, 0xe7ba52, 0x7b4173, 0x17a589]
  set size ratio -1
  set tics font ",8"
  set xtics 25
  set ytics 25
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("SAA_re_rad")*1000):(column("SAA_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("SAA_re_rad")*1000)*1.1):((column("SAA_im_rad")*1000)*1.1):((column("SAA_magnitude_rad")*1000) > 5.6437 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SIER (mrad/a.u.)"
  set xlabel "Re"
  set xrange [-150:150]
  set ylabel "Im"
  set yrange [-150:150]
  unset key
  array input_colour[15] = [0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x393b79, 0x637939, 0xe7ba52, 0x7b4173, 0x17a589]
  set size ratio -1
  set tics font ",8"
  set xtics 75
  set ytics 75
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("SIER_re_rad")*1000):(column("SIER_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("SIER_re_rad")*1000)*1.1):((column("SIER_im_rad")*1000)*1.1):((column("SIER_magnitude_rad")*1000) > 14.4886 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "EFE (mrad/a.u.)"
  set xlabel "Re"
  set xrange [-150:150]
  set ylabel "Im"
  set yrange [-150:150]
  unset key
  array input_colour[15] = [0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x393b79, 0x637939, 0xe7ba52, 0x7b4173, 0x17a589]
  set size ratio -1
  set tics font ",8"
  set xtics 75
  set ytics 75
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("EFE_re_rad")*1000):(column("EFE_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("EFE_re_rad")*1000)*1.1):((column("EFE_im_rad")*1000)*1.1):((column("EFE_magnitude_rad")*1000) > 13.218 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FPS (mrad/a.u.)"
  set xlabel "Re"
  set xrange [-500:500]
  set ylabel "Im"
  set yrange [-500:500]
  unset key
  array input_colour[15] = [0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x393b79, 0x637939, 0xe7ba52, 0x7b4173, 0x17a589]
  set size ratio -1
  set tics font ",8"
  set xtics 250
  set ytics 250
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("FPS_re_rad")*1000):(column("FPS_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("FPS_re_rad")*1000)*1.1):((column("FPS_im_rad")*1000)*1.1):((column("FPS_magnitude_rad")*1000) > 60.498 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WFE (mrad/a.u.)"
  set xlabel "Re"
  set xrange [-800:800]
  set ylabel "Im"
  set yrange [-800:800]
  unset key
  array input_colour[15] = [0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x393b79, 0x637939, 0xe7ba52, 0x7b4173, 0x17a589]
  set size ratio -1
  set tics font ",8"
  set xtics 400
  set ytics 400
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("WFE_re_rad")*1000):(column("WFE_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("WFE_re_rad")*1000)*1.1):((column("WFE_im_rad")*1000)*1.1):((column("WFE_magnitude_rad")*1000) > 85.1096 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WRUD (mrad/a.u.)"
  set xlabel "Re"
  set xrange [-800:800]
  set ylabel "Im"
  set yrange [-800:800]
  unset key
  array input_colour[15] = [0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x393b79, 0x637939, 0xe7ba52, 0x7b4173, 0x17a589]
  set size ratio -1
  set tics font ",8"
  set xtics 400
  set ytics 400
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("WRUD_re_rad")*1000):(column("WRUD_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("WRUD_re_rad")*1000)*1.1):((column("WRUD_im_rad")*1000)*1.1):((column("WRUD_magnitude_rad")*1000) > 85.9753 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  unset multiplot
  set output
}
