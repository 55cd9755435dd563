#!/bin/bash
# Random search of section 3b: the law's gains together with estimated velocities
# (tuning set: nominal plant, sin 2t, sensor seed 1000, weight seed 0, gamma 0.2).
# Usage: bash realloop-study/search2.sh N H > out.txt
exec bash "$(dirname "$0")/random_search.sh" 11 \
  "vbw:100:2000 s4:0.05:1 g2:0.01:2 s3:0.2:1 omega:300:6000 kappa:3:20" "${1:-100}" "${2:-1e-4}"
