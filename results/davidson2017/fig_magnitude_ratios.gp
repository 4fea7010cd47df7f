# fig_magnitude_ratios.gp, written by tremor: magnitude ratios over the band
# Redraws fig_magnitude_ratios.svg and fig_magnitude_ratios.png from the data beside it (magnitude_ratios.csv):
#   gnuplot fig_magnitude_ratios.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1200,555 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_magnitude_ratios.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1200,555 noenhanced font "Arial,10" background rgb "white"; set output "fig_magnitude_ratios.png" }
  reset
  set multiplot layout 2,4 rowsfirst margins 0.07,0.985,0.0900901,0.895495 spacing 0.045,0.0990991
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SFE"
  set xrange [4:12]
  set ylabel "mrad/(N m)"
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("SFE->SFE") > 0 ? column("SFE->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SFE->SAA") > 0 ? column("SFE->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SFE->SIER") > 0 ? column("SFE->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SFE->EFE") > 0 ? column("SFE->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SFE->FPS") > 0 ? column("SFE->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SFE->WFE") > 0 ? column("SFE->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SFE->WRUD") > 0 ? column("SFE->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SAA"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("SAA->SFE") > 0 ? column("SAA->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SAA->SAA") > 0 ? column("SAA->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SAA->SIER") > 0 ? column("SAA->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SAA->EFE") > 0 ? column("SAA->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SAA->FPS") > 0 ? column("SAA->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SAA->WFE") > 0 ? column("SAA->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SAA->WRUD") > 0 ? column("SAA->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "SIER"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("SIER->SFE") > 0 ? column("SIER->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SIER->SAA") > 0 ? column("SIER->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SIER->SIER") > 0 ? column("SIER->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SIER->EFE") > 0 ? column("SIER->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SIER->FPS") > 0 ? column("SIER->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SIER->WFE") > 0 ? column("SIER->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("SIER->WRUD") > 0 ? column("SIER->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "EFE"
  set xlabel "frequency (Hz)"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("EFE->SFE") > 0 ? column("EFE->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("EFE->SAA") > 0 ? column("EFE->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("EFE->SIER") > 0 ? column("EFE->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("EFE->EFE") > 0 ? column("EFE->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("EFE->FPS") > 0 ? column("EFE->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("EFE->WFE") > 0 ? column("EFE->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("EFE->WRUD") > 0 ? column("EFE->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FPS"
  set xlabel "frequency (Hz)"
  set xrange [4:12]
  set ylabel "mrad/(N m)"
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("FPS->SFE") > 0 ? column("FPS->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FPS->SAA") > 0 ? column("FPS->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FPS->SIER") > 0 ? column("FPS->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FPS->EFE") > 0 ? column("FPS->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FPS->FPS") > 0 ? column("FPS->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FPS->WFE") > 0 ? column("FPS->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FPS->WRUD") > 0 ? column("FPS->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WFE"
  set xlabel "frequency (Hz)"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("WFE->SFE") > 0 ? column("WFE->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WFE->SAA") > 0 ? column("WFE->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WFE->SIER") > 0 ? column("WFE->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WFE->EFE") > 0 ? column("WFE->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WFE->FPS") > 0 ? column("WFE->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WFE->WFE") > 0 ? column("WFE->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WFE->WRUD") > 0 ? column("WFE->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "WRUD"
  set xlabel "frequency (Hz)"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("WRUD->SFE") > 0 ? column("WRUD->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WRUD->SAA") > 0 ? column("WRUD->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WRUD->SIER") > 0 ? column("WRUD->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WRUD->EFE") > 0 ? column("WRUD->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WRUD->FPS") > 0 ? column("WRUD->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WRUD->WFE") > 0 ? column("WRUD->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("WRUD->WRUD") > 0 ? column("WRUD->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set xrange [0:1]
  set yrange [0:1]
  set key inside center center horizontal Left reverse maxcols 8 samplen 2.5 spacing 1.1 width 1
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
       NaN with lines lw 2 lc rgb "#000000" title "WRUD", \
       NaN with lines dt 2 lc rgb "#888888" title "8 Hz"
  unset multiplot
  set output
}
