#!/bin/bash
# Validation set (SETS.md): sensor seeds 2000..2019, weight seeds 0..19, sin 2t, noisy sensors.
# Usage: bash realloop-study/validation.sh > realloop-study/validation-output.txt
B=./target/release/realloop-study
V="seeds=20 seed0=2000"
run() {
  for plant in $3; do
    for c in "ctl=cf" "ctl=composite" "ctl=composite vbw=200" "ctl=tuned" "ctl=tuned vbw=200" "ctl=slow gamma=0.2 rate=50" "ctl=slow gamma=0.2 rate=50 vbw=200"; do
      echo "[$c delay=$2] $($B $V h=$1 delay=$2 plant=$plant $c | tr '\n' ' ')"
    done
  done
}
run 1e-3 0 "nominal Kx0.7mx1.4 payload coulomb"
run 1e-3 1 "nominal"
run 2e-3 0 "nominal"
run 1e-4 0 "nominal"
