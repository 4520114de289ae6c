#!/usr/bin/env bash
# Rebuilds the figures of docs/paper.md (docs/figures/paper_*.png) and its tables (the blocks
# between "<!-- begin NAME: ..." and "<!-- end NAME -->") from docs/data/paper/ only. Seconds; CI
# runs it. Needs gnuplot with the pngcairo terminal (Debian: gnuplot-nox, which scripts/deps.sh
# installs) and python3 (standard library only). Everything is written to a temporary folder
# first and moved into place only when all of it succeeded, so a failure leaves no partial output.
#   scripts/paper/make.sh
# To refill docs/data/paper/ from its sources first: python3 scripts/paper/collect.py (committed
# data) or scripts/paper/run.sh (the simulations, hours).
set -euo pipefail
cd "$(dirname "$0")/../.."
fail() { echo "scripts/paper/make.sh: $*" >&2; exit 1; }
command -v gnuplot >/dev/null 2>&1 ||
  fail "gnuplot is missing: apt-get install gnuplot-nox (or run scripts/deps.sh)"
command -v python3 >/dev/null 2>&1 || fail "python3 is missing: apt-get install python3"
gnuplot -e 'set terminal' 2>&1 | grep -qw pngcairo ||
  fail "this gnuplot has no pngcairo terminal: apt-get install gnuplot-nox"
data=docs/data/paper
[ -f "$data/paper_values.tsv" ] || fail "$data/ is empty: python3 scripts/paper/collect.py fills it"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 scripts/paper/tables.py docs/paper.md "$tmp/paper.md" "$tmp/numbers.gp"

# Each figure's script and the data file it cannot do without (beyond those every run has).
needs() {
  case $1 in
    fig12_cn_distribution) echo u153_sweep_cn_histogram.dat ;;
    fig13_cn_size_dense) echo u153_cn_size_dense.dat ;;
    *) echo paper_values.tsv ;;
  esac
}
made=() dropped=()
for gp in scripts/paper/fig*.gp; do
  name=$(basename "$gp" .gp)
  if [ ! -f "$data/$(needs "$name")" ]; then
    dropped+=("docs/figures/paper_$name.png")
    continue
  fi
  gnuplot -e "out='$tmp/paper_$name.png'; nums='$tmp/numbers.gp'; data='$data'" "$gp" 2>"$tmp/$name.log" ||
    { cat "$tmp/$name.log" >&2; fail "gnuplot failed on $gp"; }
  # gnuplot warns on stderr without failing; a warning here is a figure to fix.
  if [ -s "$tmp/$name.log" ]; then cat "$tmp/$name.log" >&2; fail "gnuplot warned on $gp"; fi
  [ -s "$tmp/paper_$name.png" ] || fail "$gp wrote no figure"
  made+=("paper_$name.png")
done

mkdir -p docs/figures
for png in "${made[@]}"; do mv "$tmp/$png" "docs/figures/$png"; done
for png in "${dropped[@]}"; do rm -f "$png"; done  # a figure whose data is gone goes too
mv "$tmp/paper.md" docs/paper.md
echo "docs/paper.md: tables from $data/; figures: ${made[*]}"
[ ${#dropped[@]} -eq 0 ] || echo "no data for: ${dropped[*]}"
