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
  set title "SFE (mrad/(N m))"
  set xlabel "Re"
  set xrange [-3:3]
  set ylabel "Im"
  set yrange [-3:3]
  unset key
  array input_colour[7] = [0xE69F00, 0x56B4E9, 0x009E73, 0x0072B2, 0xD55E00, 0xCC79A7, 0x000000]
  set size ratio -1
  set tics font ",8"
  set xtics 1.5
  set ytics 1.5
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("SFE_re_rad")*1000):(column("SFE_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("SFE_re_rad")*1000)*1.1):((column("SFE_im_rad")*1000)*1.1):((column("SFE_magnitude_rad")*1000) > 0.371518 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SAA (mrad/(N m))"
  set xlabel "Re"
  set xrange [-10:10]
  set ylabel "Im"
  set yrange [-10:10]
  unset key
  array input_colour[7] = [0xE69F00, 0x56B4E9, 0x009E73, 0x0072B2, 0xD55E00, 0xCC79A7, 0x000000]
  set size ratio -1
  set tics font ",8"
  set xtics 5
  set ytics 5
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("SAA_re_rad")*1000):(column("SAA_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("SAA_re_rad")*1000)*1.1):((column("SAA_im_rad")*1000)*1.1):((column("SAA_magnitude_rad")*1000) > 1.23881 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SIER (mrad/(N m))"
  set xlabel "Re"
  set xrange [-80:80]
  set ylabel "Im"
  set yrange [-80:80]
  unset key
  array input_colour[7] = [0xE69F00, 0x56B4E9, 0x009E73, 0x0072B2, 0xD55E00, 0xCC79A7, 0x000000]
  set size ratio -1
  set tics font ",8"
  set xtics 40
  set ytics 40
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("SIER_re_rad")*1000):(column("SIER_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("SIER_re_rad")*1000)*1.1):((column("SIER_im_rad")*1000)*1.1):((column("SIER_magnitude_rad")*1000) > 7.87946 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "EFE (mrad/(N m))"
  set xlabel "Re"
  set xrange [-40:40]
  set ylabel "Im"
  set yrange [-40:40]
  unset key
  array input_colour[7] = [0xE69F00, 0x56B4E9, 0x009E73, 0x0072B2, 0xD55E00, 0xCC79A7, 0x000000]
  set size ratio -1
  set tics font ",8"
  set xtics 20
  set ytics 20
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("EFE_re_rad")*1000):(column("EFE_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("EFE_re_rad")*1000)*1.1):((column("EFE_im_rad")*1000)*1.1):((column("EFE_magnitude_rad")*1000) > 4.65945 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FPS (mrad/(N m))"
  set xlabel "Re"
  set xrange [-300:300]
  set ylabel "Im"
  set yrange [-300:300]
  unset key
  array input_colour[7] = [0xE69F00, 0x56B4E9, 0x009E73, 0x0072B2, 0xD55E00, 0xCC79A7, 0x000000]
  set size ratio -1
  set tics font ",8"
  set xtics 150
  set ytics 150
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("FPS_re_rad")*1000):(column("FPS_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("FPS_re_rad")*1000)*1.1):((column("FPS_im_rad")*1000)*1.1):((column("FPS_magnitude_rad")*1000) > 34.2222 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WFE (mrad/(N m))"
  set xlabel "Re"
  set xrange [-400:400]
  set ylabel "Im"
  set yrange [-400:400]
  unset key
  array input_colour[7] = [0xE69F00, 0x56B4E9, 0x009E73, 0x0072B2, 0xD55E00, 0xCC79A7, 0x000000]
  set size ratio -1
  set tics font ",8"
  set xtics 200
  set ytics 200
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("WFE_re_rad")*1000):(column("WFE_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("WFE_re_rad")*1000)*1.1):((column("WFE_im_rad")*1000)*1.1):((column("WFE_magnitude_rad")*1000) > 46.1898 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WRUD (mrad/(N m))"
  set xlabel "Re"
  set xrange [-250:250]
  set ylabel "Im"
  set yrange [-250:250]
  unset key
  array input_colour[7] = [0xE69F00, 0x56B4E9, 0x009E73, 0x0072B2, 0xD55E00, 0xCC79A7, 0x000000]
  set size ratio -1
  set tics font ",8"
  set xtics 125
  set ytics 125
  set format x "%g"
  set format y "%g"
  set xzeroaxis lc rgb "#999999"
  set yzeroaxis lc rgb "#999999"
  set xlabel offset 0,0.5
  set ylabel offset 1.5,0
  plot "phasors.csv" using (0):(0):(column("WRUD_re_rad")*1000):(column("WRUD_im_rad")*1000):(input_colour[int($0) % |input_colour| + 1]) with vectors head filled size screen 0.009,20 lw 1.6 lc rgb variable notitle, \
       "phasors.csv" using ((column("WRUD_re_rad")*1000)*1.1):((column("WRUD_im_rad")*1000)*1.1):((column("WRUD_magnitude_rad")*1000) > 30.4584 ? stringcolumn("input") : "") with labels font ",8" tc rgb "#222222" notitle
  unset multiplot
  set output
}
