# fig_magnitude_ratios.gp, written by tremor: magnitude ratios over the band
# Redraws fig_magnitude_ratios.svg and fig_magnitude_ratios.png from the data beside it (magnitude_ratios.csv):
#   gnuplot fig_magnitude_ratios.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1200,780 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_magnitude_ratios.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1200,780 noenhanced font "Arial,10" background rgb "white"; set output "fig_magnitude_ratios.png" }
  reset
  set multiplot layout 3,5 rowsfirst margins 0.07,0.985,0.0641026,0.925641 spacing 0.045,0.0705128
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "DELT1"
  set xrange [4:12]
  set ylabel "mrad/a.u."
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT1->SFE") > 0 ? column("DELT1->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT1->SAA") > 0 ? column("DELT1->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT1->SIER") > 0 ? column("DELT1->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT1->EFE") > 0 ? column("DELT1->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT1->FPS") > 0 ? column("DELT1->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT1->WFE") > 0 ? column("DELT1->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT1->WRUD") > 0 ? column("DELT1->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "DELT2"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT2->SFE") > 0 ? column("DELT2->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT2->SAA") > 0 ? column("DELT2->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT2->SIER") > 0 ? column("DELT2->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT2->EFE") > 0 ? column("DELT2->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT2->FPS") > 0 ? column("DELT2->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT2->WFE") > 0 ? column("DELT2->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT2->WRUD") > 0 ? column("DELT2->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "DELT3"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT3->SFE") > 0 ? column("DELT3->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT3->SAA") > 0 ? column("DELT3->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT3->SIER") > 0 ? column("DELT3->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT3->EFE") > 0 ? column("DELT3->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT3->FPS") > 0 ? column("DELT3->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT3->WFE") > 0 ? column("DELT3->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("DELT3->WRUD") > 0 ? column("DELT3->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "PECM2"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("PECM2->SFE") > 0 ? column("PECM2->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PECM2->SAA") > 0 ? column("PECM2->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PECM2->SIER") > 0 ? column("PECM2->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PECM2->EFE") > 0 ? column("PECM2->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PECM2->FPS") > 0 ? column("PECM2->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PECM2->WFE") > 0 ? column("PECM2->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PECM2->WRUD") > 0 ? column("PECM2->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "BIClong"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("BIClong->SFE") > 0 ? column("BIClong->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BIClong->SAA") > 0 ? column("BIClong->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BIClong->SIER") > 0 ? column("BIClong->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BIClong->EFE") > 0 ? column("BIClong->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BIClong->FPS") > 0 ? column("BIClong->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BIClong->WFE") > 0 ? column("BIClong->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BIClong->WRUD") > 0 ? column("BIClong->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "BICshort"
  set xrange [4:12]
  set ylabel "mrad/a.u."
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("BICshort->SFE") > 0 ? column("BICshort->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BICshort->SAA") > 0 ? column("BICshort->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BICshort->SIER") > 0 ? column("BICshort->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BICshort->EFE") > 0 ? column("BICshort->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BICshort->FPS") > 0 ? column("BICshort->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BICshort->WFE") > 0 ? column("BICshort->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BICshort->WRUD") > 0 ? column("BICshort->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "TRIlong"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlong->SFE") > 0 ? column("TRIlong->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlong->SAA") > 0 ? column("TRIlong->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlong->SIER") > 0 ? column("TRIlong->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlong->EFE") > 0 ? column("TRIlong->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlong->FPS") > 0 ? column("TRIlong->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlong->WFE") > 0 ? column("TRIlong->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlong->WRUD") > 0 ? column("TRIlong->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "TRIlat"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlat->SFE") > 0 ? column("TRIlat->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlat->SAA") > 0 ? column("TRIlat->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlat->SIER") > 0 ? column("TRIlat->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlat->EFE") > 0 ? column("TRIlat->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlat->FPS") > 0 ? column("TRIlat->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlat->WFE") > 0 ? column("TRIlat->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("TRIlat->WRUD") > 0 ? column("TRIlat->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "BRA"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRA->SFE") > 0 ? column("BRA->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRA->SAA") > 0 ? column("BRA->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRA->SIER") > 0 ? column("BRA->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRA->EFE") > 0 ? column("BRA->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRA->FPS") > 0 ? column("BRA->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRA->WFE") > 0 ? column("BRA->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRA->WRUD") > 0 ? column("BRA->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "BRD"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRD->SFE") > 0 ? column("BRD->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRD->SAA") > 0 ? column("BRD->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRD->SIER") > 0 ? column("BRD->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRD->EFE") > 0 ? column("BRD->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRD->FPS") > 0 ? column("BRD->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRD->WFE") > 0 ? column("BRD->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("BRD->WRUD") > 0 ? column("BRD->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "PT"
  set xlabel "frequency (Hz)"
  set xrange [4:12]
  set ylabel "mrad/a.u."
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("PT->SFE") > 0 ? column("PT->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PT->SAA") > 0 ? column("PT->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PT->SIER") > 0 ? column("PT->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PT->EFE") > 0 ? column("PT->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PT->FPS") > 0 ? column("PT->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PT->WFE") > 0 ? column("PT->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("PT->WRUD") > 0 ? column("PT->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FCR"
  set xlabel "frequency (Hz)"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCR->SFE") > 0 ? column("FCR->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCR->SAA") > 0 ? column("FCR->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCR->SIER") > 0 ? column("FCR->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCR->EFE") > 0 ? column("FCR->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCR->FPS") > 0 ? column("FCR->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCR->WFE") > 0 ? column("FCR->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCR->WRUD") > 0 ? column("FCR->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FCU"
  set xlabel "frequency (Hz)"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCU->SFE") > 0 ? column("FCU->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCU->SAA") > 0 ? column("FCU->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCU->SIER") > 0 ? column("FCU->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCU->EFE") > 0 ? column("FCU->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCU->FPS") > 0 ? column("FCU->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCU->WFE") > 0 ? column("FCU->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("FCU->WRUD") > 0 ? column("FCU->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "ECR"
  set xlabel "frequency (Hz)"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECR->SFE") > 0 ? column("ECR->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECR->SAA") > 0 ? column("ECR->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECR->SIER") > 0 ? column("ECR->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECR->EFE") > 0 ? column("ECR->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECR->FPS") > 0 ? column("ECR->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECR->WFE") > 0 ? column("ECR->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECR->WRUD") > 0 ? column("ECR->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "ECU"
  set xlabel "frequency (Hz)"
  set xrange [4:12]
  set logscale y
  set format y "%g"
  unset key
  set tics font ",9"
  set mytics 10
  set arrow from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb "#888888" back
  plot "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECU->SFE") > 0 ? column("ECU->SFE")*1000 : NaN) with lines lw 1.5 lc rgb "#E69F00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECU->SAA") > 0 ? column("ECU->SAA")*1000 : NaN) with lines lw 1.5 lc rgb "#56B4E9" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECU->SIER") > 0 ? column("ECU->SIER")*1000 : NaN) with lines lw 1.5 lc rgb "#009E73" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECU->EFE") > 0 ? column("ECU->EFE")*1000 : NaN) with lines lw 1.5 lc rgb "#0072B2" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECU->FPS") > 0 ? column("ECU->FPS")*1000 : NaN) with lines lw 1.5 lc rgb "#D55E00" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECU->WFE") > 0 ? column("ECU->WFE")*1000 : NaN) with lines lw 1.5 lc rgb "#CC79A7" notitle, \
       "magnitude_ratios.csv" using (column("frequency_hz")):(column("ECU->WRUD") > 0 ? column("ECU->WRUD")*1000 : NaN) with lines lw 1.5 lc rgb "#000000" notitle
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
  set bmargin at screen 0.964103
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
