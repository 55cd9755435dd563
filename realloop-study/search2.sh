#!/bin/bash
# Random search of section 3b: the law's gains together with estimated velocities
# (tuning set: nominal plant, sin 2t, sensor seed 1000, weight seed 0, gamma 0.2).
# Usage: bash realloop-study/search2.sh N H > out.txt
B=./target/release/realloop-study
N=${1:-100}; H=${2:-1e-4}
python3 - "$N" <<'PY' | while read -r cfg; do
import random, sys, math
random.seed(11)
for _ in range(int(sys.argv[1])):
    lg = lambda a, b: math.exp(random.uniform(math.log(a), math.log(b)))
    print(f"vbw={lg(100,2000):.3g} s4={lg(0.05,1):.3g} g2={lg(0.01,2):.3g} s3={lg(0.2,1):.3g} omega={lg(300,6000):.3g} kappa={lg(3,20):.3g}")
PY
  echo "$cfg | $($B seeds=1 gamma=0.2 h=$H $cfg)"
done
