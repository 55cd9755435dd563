#!/bin/bash
# Validation set (SETS.md) for the singular-perturbation RNN-DSC (STUDY.md section 9), with
# the planned start as the FMU has it (plan=1): sensor seeds 2000..2019, weight seeds 0..19,
# sin 2t, noisy sensors. Usage: bash realloop-study/validation-sp.sh > realloop-study/validation-sp-output.txt
B=./target/release/realloop-study
V="seeds=20 seed0=2000 ctl=sp plan=1"
run() {
  for plant in $3; do
    for c in "" "vbw=200"; do
      echo "[sp $c delay=$2] $(nice $B $V h=$1 delay=$2 plant=$plant $c | tr '\n' ' ')"
    done
  done
}
run 1e-4 0 "nominal"
run 1e-3 0 "nominal Kx0.7mx1.4 payload coulomb Kx1.3Jx0.7 slow-load"
run 1e-3 1 "nominal"
run 2e-3 0 "nominal"
run 2e-3 1 "nominal"
# 60 s at 1e-3 s: MSE per 10 s window, weight norms (verbose: per seed).
echo "[sp 60 s] $(nice $B $V h=1e-3 t_end=60 window=10 seeds=20 verbose=1 | tr '\n' ' ')"
# Two links (RnnDscController2: no start plan for n >= 2): 1e-4 s exact, 1e-3 s noisy.
echo "[sp 2R exact 1e-4] $(nice $B ctl=sp plant=2R seeds=20 noise=0 h=1e-4 | tr '\n' ' ')"
echo "[sp 2R noisy 1e-3] $(nice $B ctl=sp plant=2R seeds=20 seed0=2000 h=1e-3 | tr '\n' ' ')"
