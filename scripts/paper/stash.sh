#!/usr/bin/env bash
# Packs a step's unfinished run into stash/STEP/ (a .tar.xz per stage folder), to be committed, so that a later session
# on a fresh machine resumes it: scripts/paper/run.sh unpacks it where the step's folder is
# missing. A session's processes and its /work/runs end with it; the full boxes take longer than a
# session.
#   scripts/paper/stash.sh STEP FOLDER      e.g. scripts/paper/stash.sh full-C /work/runs/full/C
# It packs the stages' states, checkpoints and records and the resolved config, not the exports
# and figures (the run writes them again) nor the lock. Stop the run first (kill -TERM: it
# checkpoints); a folder whose run still holds its lock is refused.
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -eq 2 ] || { echo "usage: scripts/paper/stash.sh STEP FOLDER" >&2; exit 2; }
step=$1 dir=$2
[ -f "$dir/resolved_config.json" ] || { echo "stash.sh: $dir holds no drpack run (no resolved_config.json)" >&2; exit 2; }
if [ -f "$dir/.drpack.lock" ]; then
  pid=$(cat "$dir/.drpack.lock")
  if kill -0 "$pid" 2>/dev/null && grep -q drpack "/proc/$pid/cmdline" 2>/dev/null; then
    echo "stash.sh: drpack (pid $pid) is still running in $dir: stop it with kill -TERM $pid (it checkpoints), then stash" >&2
    exit 2
  fi
fi
# One file per stage folder, each well under a forge's 50 MB warning for a single file.
rm -rf "stash/$step.new" && mkdir -p "stash/$step.new"
parts=()
for p in "$dir"/{resolved_config.json,loose*,compact/*,target,vibration,densest}; do
  [ -e "$p" ] && parts+=("${p#"$dir"/}")
done
for p in "${parts[@]}"; do
  tar -C "$dir" -cf - "$p" | xz -T2 -6 >"stash/$step.new/$(echo "$p" | tr / _).tar.xz"
done
rm -rf "stash/$step" && mv "stash/$step.new" "stash/$step"
echo "stash/$step/: $(du -sh "stash/$step" | cut -f1) of ${parts[*]} from $dir; commit it"
