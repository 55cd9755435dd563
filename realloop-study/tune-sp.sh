#!/bin/sh
# Tuning of the singular-perturbation RNN-DSC (STUDY.md section 9) on the tuning set
# (SETS.md): nominal and the four tuning plants, h = 1e-4, 1e-3, 2e-3, gamma 0.25 and
# 0.2, noisy sensors (seeds 1000..), weight seeds 0... Usage: tune-sp.sh SEEDS key=value...
B=target/release/realloop-study
S=${1:-1}; shift
for h in 1e-4 1e-3 2e-3; do
  for pl in nominal Kx0.5 Jx1.5 mx1.5 load-step; do
    nice $B ctl=sp plan=1 seeds=$S h=$h plant=$pl "$@"
  done
done
