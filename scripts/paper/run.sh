#!/usr/bin/env bash
# Reruns the simulations behind docs/paper.md, then refills docs/data/paper/ from their outputs
# (scripts/paper/collect.py --runs ROOT) and rebuilds the doc (scripts/paper/make.sh).
#   scripts/paper/run.sh [ROOT] [THREADS]          ROOT default /work/runs, THREADS default 2
#   STEPS="u153 full-A" scripts/paper/run.sh ...   only the steps named
# Hours to days on the 2-core VM. Every stage checkpoints, so the same command resumes after any
# interruption; a finished stage is reused, not rerun. Do not run it while another process writes
# to the same folders (for instance a scripts/studies/densest/run.sh of its own into
# ROOT/densest-full, its default folder when ROOT is /work/runs).
#
# The steps, each into ROOT/STEP (wall times of earlier runs, docs/RESULTS.md at 83220a6):
#   u153             the paper's case with its two extra seeds (Table 2, Figs. 4-7, 9-13, eq. 9,
#                    the target): examples/paper.toml with repeat_seeds = [2, 3] (about 16 min,
#                    plus two depositions)
#   densest-reduced  scripts/studies/densest/run.sh reduced 25 1 (Figs. 8-9, reduced box,
#                    about 20 min)
#   densest-full     scripts/studies/densest/run.sh full 25 1 (Figs. 8-9 in the full box, hours)
#   gradings-reduced scripts/studies/gradings/run.sh ROOT/gradings-reduced 1 (U153, A, B, C in
#                    their reduced boxes, about 4 h; it rewrites docs/figures/gradings_*.png too)
#   full-A           examples/grading_A_full.toml (the paper's 10 x 10 x 30 cm box, 25 623 spheres;
#                    several hours): the same command and folder as the unfinished run of 9473c87
#                    (/work/runs/full/A, --threads 1; the thread count is not part of a stage's
#                    inputs), so it resumes that run where its checkpoints are kept
#   full-B, full-C   scripts/studies/gradings/run.sh has no full box, so this script writes the
#                    case files ROOT/cases/grading_{B,C}_full.toml: examples/grading_A_full.toml
#                    (the paper's box of examples/paper.toml with grading A) with the grading's
#                    CSV and the name substituted. Same box, platen, frictions, core and sphere settings as A. C has
#                    about 37 000 spheres at a shorter time step: about 13 h of one thread or more.
# Each finished step's summary.json is copied to docs/data/paper/runs/STEP.json, so that it can
# be committed as the step ends; ROOT/times.txt gets its wall time and drpack's commit.
# DRPACK names the binary (default build/drpack, built by scripts/build.sh if missing).
set -euo pipefail
cd "$(dirname "$0")/../.."
root=${1:-/work/runs}
threads=${2:-2}
steps=${STEPS:-u153 densest-reduced densest-full gradings-reduced full-A full-B full-C}
export DRPACK=${DRPACK:-./build/drpack}
[ -x "$DRPACK" ] || scripts/build.sh
version=$("$DRPACK" --version)
mkdir -p "$root/cases" docs/data/paper/runs

# A case file under ROOT/cases: SOURCE with sed EXPRESSIONS applied and the grading by absolute
# path. Rewritten only when it changes, so that a resumed run sees the same file.
write_case() {
  local source=$1 target=$2; shift 2
  { echo "# written by scripts/paper/run.sh from $source"
    sed -e "s|\"\\.\\./data/|\"$PWD/data/|" "$@" "$source"; } >"$target.new"
  if cmp -s "$target.new" "$target" 2>/dev/null; then rm "$target.new"; else mv "$target.new" "$target"; fi
}

# Runs one step (NAME, its output folder, the command) and records its wall time; copies each
# summary.json in the folder (its own, or its runs' one level down) for committing.
step() {
  local name=$1 out=$2; shift 2
  case " $steps " in *" $name "*) ;; *) return 0 ;; esac
  echo "== $name: $*"
  local start end s sub
  start=$(date +%s)
  "$@"
  end=$(date +%s)
  echo "$name wall_s_of_this_invocation=$((end - start)) (a resumed run: its stages' own wall times are in summary.json) finished=$(date -u +%Y-%m-%dT%H:%M:%SZ) threads=$threads $version" >>"$root/times.txt"
  for s in "$out/summary.json" "$out"/*/summary.json; do
    [ -f "$s" ] || continue
    sub=$(basename "$(dirname "$s")")
    [ "$s" = "$out/summary.json" ] && sub="" || sub="_$sub"
    cp "$s" "docs/data/paper/runs/$name$sub.json.new"
    mv "docs/data/paper/runs/$name$sub.json.new" "docs/data/paper/runs/$name$sub.json"
  done
}

write_case examples/paper.toml "$root/cases/paper_repeat.toml" -e 's/^# repeat_seeds = \[2, 3\]/repeat_seeds = [2, 3]/'
grep -q '^repeat_seeds = \[2, 3\]' "$root/cases/paper_repeat.toml" ||
  { echo "run.sh: examples/paper.toml no longer has the line '# repeat_seeds = [2, 3]'" >&2; exit 2; }
for g in B C; do
  write_case examples/grading_A_full.toml "$root/cases/grading_${g}_full.toml" \
    -e "s|grading-A\\.csv|grading-$g.csv|" -e "s|^name = \"grading A full box|name = \"grading $g full box|"
  grep -q "grading-$g.csv" "$root/cases/grading_${g}_full.toml" ||
    { echo "run.sh: could not substitute grading $g into examples/grading_A_full.toml" >&2; exit 2; }
done

step u153 "$root/u153" "$DRPACK" run "$root/cases/paper_repeat.toml" -o "$root/u153" --threads "$threads"
# The densest runs write docs/data/densest/{reduced,full}_* themselves
# (scripts/studies/densest/cycle_means.py).
step densest-reduced "$root/densest-reduced" scripts/studies/densest/run.sh reduced 25 1 "$root/densest-reduced"
step densest-full "$root/densest-full" scripts/studies/densest/run.sh full 25 1 "$root/densest-full"
# scripts/studies/gradings/run.sh runs ./build/drpack, whatever DRPACK says.
step gradings-reduced "$root/gradings-reduced" scripts/studies/gradings/run.sh "$root/gradings-reduced" 1
step full-A "$root/full/A" "$DRPACK" run examples/grading_A_full.toml -o "$root/full/A" --threads "$threads"
step full-B "$root/full/B" "$DRPACK" run "$root/cases/grading_B_full.toml" -o "$root/full/B" --threads "$threads"
step full-C "$root/full/C" "$DRPACK" run "$root/cases/grading_C_full.toml" -o "$root/full/C" --threads "$threads"

python3 scripts/paper/collect.py --runs "$root"
scripts/paper/make.sh
echo "docs/paper.md rebuilt from $root; summaries to commit: docs/data/paper/runs/"
