#!/bin/bash
# Learning curves of the singular-perturbation RNN-DSC (STUDY.md section 9c): validation
# plants (reported, not tuned on), h = 1e-3, noisy sensors (seed 2000), gamma 0.2, weight
# seed 0, 60 s, MSE per period (pi s) of sin 2t, with the planned start.
# Usage: bash realloop-study/learning-sp.sh > realloop-study/learning-sp-output.txt
B=./target/release/realloop-study
for plant in coulomb Kx0.7mx1.4 payload slow-load; do
  for a in "none:k_i=0 hidden=0" "integrator:hidden=0" "bias-only:k_i=0 hidden=1 init_hidden=0 init_alpha=0 rate=200" \
           "RNN:k_i=0" "RNN+integrator:" ; do
    name=${a%%:*}; keys=${a#*:}
    echo "[$plant $name] $(nice $B ctl=sp plan=1 plant=$plant h=1e-3 seed0=2000 seeds=1 gamma=0.2 t_end=60 window=3.14159265358979 verbose=1 $keys 2>/dev/null | head -1)"
  done
done
