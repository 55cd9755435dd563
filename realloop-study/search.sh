#!/bin/bash
# Random search over the command-filtered law's gains in the noisy loop
# (tuning set: nominal plant, sin 2t, sensor seed 1000, weight seed 0, gamma 0.2).
# Usage: bash realloop-study/search.sh N H > out.txt
B=./target/release/realloop-study
N=${1:-100}; H=${2:-1e-4}
python3 - "$N" <<'PY' | while read -r cfg; do
import random, sys, math
random.seed(10)
for _ in range(int(sys.argv[1])):
    lg = lambda a, b: math.exp(random.uniform(math.log(a), math.log(b)))
    print(f"s4={lg(0.02,1):.3g} g2={lg(0.001,2):.3g} s3={lg(0.1,1):.3g} omega={lg(300,6000):.3g} g1={lg(0.1,1):.3g} kappa={lg(2,20):.3g}")
PY
  echo "$cfg | $($B seeds=1 gamma=0.2 h=$H $cfg)"
done
