# fig_impulse_responses.gp, written by tremor: impulse responses of every pair
# Redraws fig_impulse_responses.svg and fig_impulse_responses.png from the data beside it (impulse_responses.csv):
#   gnuplot fig_impulse_responses.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1200,780 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_impulse_responses.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1200,780 noenhanced font "Arial,10" background rgb "white"; set output "fig_impulse_responses.png" }
  reset
  set multiplot layout 3,5 rowsfirst margins 0.065,0.985,0.0641026,0.925641 spacing 0.05,0.0705128
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "DELT1"
  set xrange [0:4]
  set ylabel "rad/(a.u. s)"
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("DELT1->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT1->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT1->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT1->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT1->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT1->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT1->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "DELT2"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("DELT2->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT2->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT2->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT2->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT2->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT2->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT2->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "DELT3"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("DELT3->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT3->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT3->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT3->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT3->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT3->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("DELT3->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "PECM2"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("PECM2->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PECM2->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PECM2->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PECM2->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PECM2->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PECM2->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PECM2->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "BIClong"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("BIClong->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BIClong->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BIClong->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BIClong->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BIClong->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BIClong->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BIClong->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "BICshort"
  set xrange [0:4]
  set ylabel "rad/(a.u. s)"
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("BICshort->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BICshort->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BICshort->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BICshort->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BICshort->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BICshort->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BICshort->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "TRIlong"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("TRIlong->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlong->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlong->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlong->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlong->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlong->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlong->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "TRIlat"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("TRIlat->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlat->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlat->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlat->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlat->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlat->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("TRIlat->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "BRA"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("BRA->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRA->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRA->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRA->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRA->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRA->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRA->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "BRD"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("BRD->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRD->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRD->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRD->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRD->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRD->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("BRD->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "PT"
  set xlabel "time (s)"
  set xrange [0:4]
  set ylabel "rad/(a.u. s)"
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("PT->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PT->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PT->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PT->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PT->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PT->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("PT->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FCR"
  set xlabel "time (s)"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("FCR->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCR->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCR->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCR->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCR->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCR->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCR->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "FCU"
  set xlabel "time (s)"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("FCU->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCU->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCU->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCU->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCU->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCU->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("FCU->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "ECR"
  set xlabel "time (s)"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("ECR->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECR->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECR->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECR->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECR->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECR->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECR->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "ECU"
  set xlabel "time (s)"
  set xrange [0:4]
  unset key
  set xzeroaxis lc rgb "#999999"
  set tics font ",9"
  set format y "%g"
  set xtics 1
  plot "impulse_responses.csv" using (column("time_s")):(column("ECU->SFE")) with lines lw 1.3 dt 1 lc rgb "#E69F00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECU->SAA")) with lines lw 1.3 dt 1 lc rgb "#56B4E9" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECU->SIER")) with lines lw 1.3 dt 1 lc rgb "#009E73" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECU->EFE")) with lines lw 1.3 dt 1 lc rgb "#0072B2" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECU->FPS")) with lines lw 1.3 dt 1 lc rgb "#D55E00" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECU->WFE")) with lines lw 1.3 dt 1 lc rgb "#CC79A7" notitle, \
       "impulse_responses.csv" using (column("time_s")):(column("ECU->WRUD")) with lines lw 1.3 dt 1 lc rgb "#000000" notitle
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
       NaN with lines lw 2 lc rgb "#000000" title "WRUD"
  unset multiplot
  set output
}
