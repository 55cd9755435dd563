#!/bin/bash
# Random search over the command-filtered law's gains in the noisy loop
# (tuning set: nominal plant, sin 2t, sensor seed 1000, weight seed 0, gamma 0.2).
# Usage: bash realloop-study/search.sh N H > out.txt
exec bash "$(dirname "$0")/random_search.sh" 10 \
  "s4:0.02:1 g2:0.001:2 s3:0.1:1 omega:300:6000 g1:0.1:1 kappa:2:20" "${1:-100}" "${2:-1e-4}"
