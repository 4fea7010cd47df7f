# fig_top_contributors.gp, written by tremor: largest tremor per input and largest contributor per DOF
# Redraws fig_top_contributors.svg and fig_top_contributors.png from the data beside it (top_dof_per_input.csv, top_input_per_dof.csv):
#   gnuplot fig_top_contributors.gp

do for [terminal_index = 1:2] {
  if (terminal_index == 1) { set terminal svg size 1000,468 fixed noenhanced font "Arial,11" background rgb "white"; set output "fig_top_contributors.svg" }
  if (terminal_index == 2) { set terminal pngcairo size 1000,468 noenhanced font "Arial,10" background rgb "white"; set output "fig_top_contributors.png" }
  reset
  set multiplot
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "DOF with the largest tremor, per torque input"
  set xrange [3.875:12.125]
  set yrange [6.5:-0.5]
  set key at screen 0.815, screen 0.9359 left top vertical Left reverse font ",9" samplen 1.2 spacing 0.9 maxrows 7
  dof_colour(s) = (s eq "SFE") ? 0xE69F00 : (s eq "SAA") ? 0x56B4E9 : (s eq "SIER") ? 0x009E73 : (s eq "EFE") ? 0x0072B2 : (s eq "FPS") ? 0xD55E00 : (s eq "WFE") ? 0xCC79A7 : (s eq "WRUD") ? 0x000000 : 0xbbbbbb
  set lmargin at screen 0.095
  set rmargin at screen 0.8
  set tmargin at screen 0.9359
  set bmargin at screen 0.6068
  set ytics font ",9" ("SFE" 0, "SAA" 1, "SIER" 2, "EFE" 3, "FPS" 4, "WFE" 5, "WRUD" 6)
  set grid noytics noxtics
  set border 15
  set style fill solid 1.0 noborder
  set tics font ",9"
  plot "top_dof_per_input.csv" using (column("frequency_hz")):(0):(0.125):(0.5):(dof_colour(stringcolumn(2))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(1):(0.125):(0.5):(dof_colour(stringcolumn(3))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(2):(0.125):(0.5):(dof_colour(stringcolumn(4))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(3):(0.125):(0.5):(dof_colour(stringcolumn(5))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(4):(0.125):(0.5):(dof_colour(stringcolumn(6))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(5):(0.125):(0.5):(dof_colour(stringcolumn(7))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(6):(0.125):(0.5):(dof_colour(stringcolumn(8))) with boxxyerror lc rgb variable notitle, \
       NaN with boxes fs solid 1.0 lc rgb "#E69F00" title "SFE", \
       NaN with boxes fs solid 1.0 lc rgb "#56B4E9" title "SAA", \
       NaN with boxes fs solid 1.0 lc rgb "#009E73" title "SIER", \
       NaN with boxes fs solid 1.0 lc rgb "#0072B2" title "EFE", \
       NaN with boxes fs solid 1.0 lc rgb "#D55E00" title "FPS", \
       NaN with boxes fs solid 1.0 lc rgb "#CC79A7" title "WFE", \
       NaN with boxes fs solid 1.0 lc rgb "#000000" title "WRUD"
  reset
  set datafile separator comma
  set datafile missing "nan"
  set border 3 lc rgb "#444444"
  set tics nomirror out scale 0.6
  set grid back lc rgb "#e4e4e4" lw 1 dt 1
  set title "largest contributor, per DOF"
  set xlabel "frequency (Hz)"
  set xrange [3.875:12.125]
  set yrange [6.5:-0.5]
  set key at screen 0.815, screen 0.4466 left top vertical Left reverse font ",9" samplen 1.2 spacing 0.9 maxrows 7
  input_colour(s) = (s eq "SFE") ? 0xE69F00 : (s eq "SAA") ? 0x56B4E9 : (s eq "SIER") ? 0x009E73 : (s eq "EFE") ? 0x0072B2 : (s eq "FPS") ? 0xD55E00 : (s eq "WFE") ? 0xCC79A7 : (s eq "WRUD") ? 0x000000 : 0xbbbbbb
  set lmargin at screen 0.095
  set rmargin at screen 0.8
  set tmargin at screen 0.4466
  set bmargin at screen 0.1175
  set ytics font ",9" ("SFE" 0, "SAA" 1, "SIER" 2, "EFE" 3, "FPS" 4, "WFE" 5, "WRUD" 6)
  set grid noytics noxtics
  set border 15
  set style fill solid 1.0 noborder
  set tics font ",9"
  plot "top_input_per_dof.csv" using (column("frequency_hz")):(0):(0.125):(0.5):(input_colour(stringcolumn(2))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(1):(0.125):(0.5):(input_colour(stringcolumn(3))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(2):(0.125):(0.5):(input_colour(stringcolumn(4))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(3):(0.125):(0.5):(input_colour(stringcolumn(5))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(4):(0.125):(0.5):(input_colour(stringcolumn(6))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(5):(0.125):(0.5):(input_colour(stringcolumn(7))) with boxxyerror lc rgb variable notitle, \
       "" using (column("frequency_hz")):(6):(0.125):(0.5):(input_colour(stringcolumn(8))) with boxxyerror lc rgb variable notitle, \
       NaN with boxes fs solid 1.0 lc rgb "#E69F00" title "SFE", \
       NaN with boxes fs solid 1.0 lc rgb "#56B4E9" title "SAA", \
       NaN with boxes fs solid 1.0 lc rgb "#009E73" title "SIER", \
       NaN with boxes fs solid 1.0 lc rgb "#0072B2" title "EFE", \
       NaN with boxes fs solid 1.0 lc rgb "#D55E00" title "FPS", \
       NaN with boxes fs solid 1.0 lc rgb "#CC79A7" title "WFE", \
       NaN with boxes fs solid 1.0 lc rgb "#000000" title "WRUD"
  unset multiplot
  set output
}
