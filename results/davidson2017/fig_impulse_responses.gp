# fig_impulse_responses.gp, written by tremor: impulse responses of every pair
# Redraws fig_impulse_responses.svg and fig_impulse_responses.png from the data beside it (impulse_responses.csv):
#   gnuplot fig_impulse_responses.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1200,555 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_impulse_responses.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1200,555 noenhanced font "Arial,10" background rgb "white"; set output "fig_impulse_responses.png" }
  reset
  set multiplot layout 2,4 rowsfirst margins 0.065,0.985,0.0900901,0.895495 spacing 0.05,0.0990991
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SFE"
  set xrange [0:3.5]
  set ylabel "rad/(N m s)"
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("SFE->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SFE->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SFE->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SFE->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SFE->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SFE->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SFE->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SAA"
  set xrange [0:3.5]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("SAA->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SAA->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SAA->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SAA->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SAA->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SAA->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SAA->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SIER"
  set xrange [0:3.5]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("SIER->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SIER->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SIER->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SIER->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SIER->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SIER->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("SIER->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "EFE"
  set xlabel "time (s)"
  set xrange [0:3.5]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("EFE->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("EFE->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("EFE->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("EFE->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("EFE->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("EFE->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("EFE->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FPS"
  set xlabel "time (s)"
  set xrange [0:3.5]
  set ylabel "rad/(N m s)"
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("FPS->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FPS->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FPS->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FPS->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FPS->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FPS->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FPS->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WFE"
  set xlabel "time (s)"
  set xrange [0:3.5]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("WFE->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WFE->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WFE->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WFE->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WFE->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WFE->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WFE->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WRUD"
  set xlabel "time (s)"
  set xrange [0:3.5]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("WRUD->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WRUD->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WRUD->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WRUD->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WRUD->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WRUD->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("WRUD->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [0:1]
  set yrange [0:1]
  set key inside center center horizontal Left reverse maxcols 7 samplen 2.5 spacing 1.1 width 1
  set lmargin at screen 0.1
  set rmargin at screen 0.9
  set bmargin at screen 0.94955
  set tmargin at screen 1
  unset border
  unset tics
  unset grid
  plot NaN with lines lw 2 lc rgb "#E69F00" title "SFE", \
       NaN with lines lw 2 lc rgb "#56B4E9" title "SAA", \
       NaN with lines lw 2 lc rgb "#009E73" title "SIER", \
       NaN with lines lw 2 lc rgb "#0072B2" title "EFE", \
       NaN with lines lw 2 lc rgb "#D55E00" title "FPS", \
       NaN with lines lw 2 lc rgb "#CC79A7" title "WFE", \
       NaN with lines lw 2 lc rgb "#000000" title "WRUD"
  unset multiplot
  set output
}
