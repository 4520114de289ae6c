#!/usr/bin/env bash
# The ready-to-run decks held in LAMMPS, LIGGGHTS and YADE on a given drpack state for longer than
# CI does: the same checks as regression/test_peer_decks (docs/decks.md has the results).
#   scripts/studies/decks_hold.sh STATE.drpk [STEPS]     (default 20000 steps)
set -euo pipefail
cd "$(dirname "$0")/../.."
state=$(realpath "${1:?usage: scripts/studies/decks_hold.sh STATE.drpk [STEPS]}")
DRPACK_DECK_STATE=$state DRPACK_DECK_STEPS=${2:-20000} OMP_NUM_THREADS=1 \
  ./build/tests/drpack_regression_tests --gtest_filter='PeerDecks*' | grep -E "deck hold|OK \]|FAILED|Failure|evaluates"
