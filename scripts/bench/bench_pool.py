#!/usr/bin/env python3
"""Pools the runs of several `scripts/bench/bench.sh` results (docs/data/bench_*.json) of one engine.

    scripts/bench/bench_pool.py docs/data/bench_A.json docs/data/bench_B.json ...

One script run gives medians of 5 runs each, and on a noisy machine its ratios swing from one
script run to the next (docs/PERFORMANCE.md). Pooling every run of the same engine gives the
median of several runs that the ratios are judged by: 2 threads / 1 thread and per core
(drpack 1 thread / LAMMPS 1 process), plus the same ratios taken per repeat (adjacent runs).
"""
import json
import statistics
import sys


def rates(rows, engine, threads):
    # Pinned 1-thread runs (cpu "0" / "1") are a diagnostic, not the baseline.
    return [r["particle_steps_per_second"] for r in rows
            if r["engine"] == engine and r["threads"] == threads and r.get("cpu", "any") == "any"]


def main(paths):
    pooled = {k: [] for k in ("d1", "d2", "l1", "l2")}
    per_repeat = {"2/1": [], "per core": []}
    for path in paths:
        rows = json.load(open(path))["runs"]
        d1, d2, l1, l2 = (rates(rows, "drpack", 1), rates(rows, "drpack", 2),
                          rates(rows, "lammps", 1), rates(rows, "lammps", 2))
        for k, v in zip(pooled, (d1, d2, l1, l2)):
            pooled[k] += v
        per_repeat["2/1"] += [b / a for a, b in zip(d1, d2)]
        per_repeat["per core"] += [a / b for a, b in zip(d1, l1)]
        print(f"{path}: 2/1 {statistics.median(d2) / statistics.median(d1):.2f}, "
              f"per core {statistics.median(d1) / statistics.median(l1):.2f}")
    med = {k: statistics.median(v) for k, v in pooled.items()}
    n = len(pooled["d1"])
    print(f"pooled, {n} runs each: drpack 1 {med['d1']:.3e}, drpack 2 {med['d2']:.3e}, "
          f"LAMMPS 1 {med['l1']:.3e}, LAMMPS 2 {med['l2']:.3e}")
    print(f"pooled ratios: drpack 2/1 {med['d2'] / med['d1']:.2f}, per core {med['d1'] / med['l1']:.2f}, "
          f"LAMMPS 2/1 {med['l2'] / med['l1']:.2f}")
    for k, v in per_repeat.items():
        print(f"per repeat {k}: median {statistics.median(v):.2f}, range {min(v):.2f}-{max(v):.2f}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
