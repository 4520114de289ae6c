#!/usr/bin/env bash
# Packs a step's unfinished run into stash/STEP.tar.xz, to be committed, so that a later session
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
mkdir -p stash
parts=()
for p in "$dir"/{resolved_config.json,loose*,compact,target,vibration,densest}; do
  [ -e "$p" ] && parts+=("${p#"$dir"/}")
done
tar -C "$dir" -cf - "${parts[@]}" | xz -T2 -6 >"stash/$step.tar.xz.new"
mv "stash/$step.tar.xz.new" "stash/$step.tar.xz"
echo "stash/$step.tar.xz: $(du -h "stash/$step.tar.xz" | cut -f1) of ${parts[*]} from $dir; commit it"
