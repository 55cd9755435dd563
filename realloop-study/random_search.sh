#!/bin/bash
# Random search over realloop-study's settings in the noisy loop (tuning set:
# nominal plant, sin 2t, sensor seed 1000, weight seed 0, gamma 0.2): N
# configurations drawn with the seed SEED, each setting of SPACE ("name:lo:hi ...")
# log-uniform in [lo, hi]; one line per configuration, "settings | summary".
# Usage: bash realloop-study/random_search.sh SEED SPACE N H > out.txt
B=./target/release/realloop-study
SEED=$1; SPACE=$2; N=${3:-100}; H=${4:-1e-4}
python3 - "$SEED" "$N" "$SPACE" <<'PY' | while read -r cfg; do
import random, sys, math
random.seed(int(sys.argv[1]))
space = [(name, float(lo), float(hi)) for name, lo, hi in (s.split(":") for s in sys.argv[3].split())]
for _ in range(int(sys.argv[2])):
    lg = lambda a, b: math.exp(random.uniform(math.log(a), math.log(b)))
    print(" ".join(f"{name}={lg(lo, hi):.3g}" for name, lo, hi in space))
PY
  echo "$cfg | $($B seeds=1 gamma=0.2 h=$H $cfg)"
done
