#!/usr/bin/env bash
# A/B of two drpack binaries on the benchmark bed, alternating them so that the machine's slow
# and fast spells fall on both (docs/PERFORMANCE.md).
#   scripts/bench/bench_ab.sh BINARY_A BINARY_B [THREADS] [ROUNDS] [STEPS] [PACKING]
# Prints one line per round: the particle-steps/s of A, then of B.
set -euo pipefail
a=$1 b=$2 threads=${3:-2} rounds=${4:-6} steps=${5:-3000}
packing=${6:-$(dirname "$0")/../../bench/data/u153_full_settled.csv}
rate() {
  "$1" bench --packing "$packing" --threads "$threads" --steps "$steps" --json |
    python3 -c "import json, sys; print('%.3e' % json.load(sys.stdin)['particle_steps_per_second'])"
}
for _ in $(seq "$rounds"); do echo "$(rate "$a") $(rate "$b")"; done
