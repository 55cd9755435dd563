#!/bin/bash
# The networks' estimates of H1, H2 against the true functions (issue 10, item 5):
# last period (pi s) of a 20 s run, exact sensors, h = 1e-4, gamma 0.2, seed 0.
B=./target/release/realloop-study
for plant in nominal payload coulomb Kx0.7mx1.4; do
  for v in "bias-only|hidden=1 init_hidden=0 g1=10 g2=10" "RNN|" "RNN+hidden|gain_hidden=1e-3"; do
    name=${v%%|*}; cfg=${v#*|}
    echo "$plant $name: $($B plant=$plant noise=0 t_end=20 gamma=0.2 seeds=1 verbose=1 $cfg | head -1 | grep -o 'mse [^ ]*\|H1.*windows' | tr '\n' ' ')"
  done
done
