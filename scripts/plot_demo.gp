# Plots of the main job (scripts/demo.sh). Variables: run (folder),
# prior_abs_error (the P prior's mean |e| per step on the evaluation set).
set datafile separator ","
set key top right
set grid
fontspec = "Liberation Sans,11"

do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 900,500 enhanced font fontspec } else { set terminal svg size 900,500 font fontspec }
  set output run."/learning_curve.".fmt
  set title "ResidualPPO on the double tank: evaluation on the fixed set"
  set xlabel "training samples"
  set ylabel "mean |e| per step (cm)"
  set yrange [0:*]
  plot run."/residual_ppo/evaluations.csv" using 1:5 skip 1 with linespoints lw 2 pt 7 title "ResidualPPO", \
       prior_abs_error with lines dt 2 lw 2 lc rgb "black" title "P prior"
  unset output
}

do for [fmt in "png svg"] {
  if (fmt eq "png") { set terminal pngcairo size 900,700 enhanced font fontspec } else { set terminal svg size 900,700 font fontspec }
  set output run."/tracking.".fmt
  set multiplot layout 2,1 title "Tracking set points 2, 6, 9, 4, 1 cm from empty tanks"
  set title ""
  set xlabel ""
  set ylabel "lower tank level x2 (cm)"
  set yrange [0:*]
  plot run."/tracking_p_prior.csv" using 1:3 skip 1 with lines dt 2 lw 2 lc rgb "black" title "set point", \
       run."/tracking_p_prior.csv" using 1:5 skip 1 with lines lw 2 title "P prior", \
       run."/tracking_residual_ppo.csv" using 1:5 skip 1 with lines lw 2 title "ResidualPPO"
  set xlabel "time (s)"
  set ylabel "pump input u (V)"
  set yrange [-0.5:10.5]
  plot run."/tracking_p_prior.csv" using 1:6 skip 2 with steps lw 1.5 title "P prior", \
       run."/tracking_residual_ppo.csv" using 1:6 skip 2 with steps lw 1.5 title "ResidualPPO"
  unset multiplot
  unset output
}
