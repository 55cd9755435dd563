#!/bin/bash
# Learning curves and network ablations (issue 10, item 5): 60 s of sin 2t, MSE per
# period (pi s), exact measurements at h = 1e-4 (the loop in which the
# command-filtered law works), gamma 0.2, weight seed 0. Validation plants.
B=./target/release/realloop-study
for plant in nominal payload coulomb Kx0.7mx1.4 slow-load; do
  for v in "none|g1=0 g2=0" "bias-only|hidden=1 init_hidden=0 g1=10 g2=10" "RNN|" "RNN+hidden|gain_hidden=1e-3"; do
    name=${v%%|*}; cfg=${v#*|}
    echo "## $plant $name"
    $B plant=$plant noise=0 t_end=60 window=3.14159265358979 gamma=0.2 seeds=1 verbose=1 $cfg
  done
done
