#!/usr/bin/env python3
"""Replays the stop rules on stages that ran on past every stop (run_on_quick.toml).

For each stage: when the rule would have stopped, the core porosity there (with its standard
error), and what the porosity did afterwards: the mean of the run's last 0.1 s and the largest
excursion after the stop, both in units of the core's standard error. A rule that loses less than
the measurement resolves has |loss| well below 1.

Usage: evaluate.py RUN_DIR [--window S] [--fraction F] [--stress-tolerance R] [--specific-ke E]
"""
import argparse
import csv
import glob
import json
import math
import os


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def slope(ts, ps):
    n = len(ts)
    mt, mp = sum(ts) / n, sum(ps) / n
    sxx = sum((t - mt) ** 2 for t in ts)
    return sum((t - mt) * (p - mp) for t, p in zip(ts, ps)) / sxx if sxx > 0 else 0.0


def stop_time(s, args, mass, platen):
    """First time at which every condition of the rule holds, or None."""
    t, p, se = s["time"], s["core_porosity"], s["core_porosity_se"]
    for i in range(len(t)):
        window = max(args.window, args.window_fraction * t[i])
        if t[i] < window:
            continue
        w = [k for k in range(i + 1) if t[k] >= t[i] - window - 1e-12]
        trend = abs(slope([t[k] for k in w], [p[k] for k in w])) * t[i]
        if trend >= args.fraction * se[i]:
            continue
        if s["translational_kinetic_energy"][i] / mass > args.specific_ke:
            continue
        if platen:
            mean_stress = sum(s["platen_stress"][k] for k in w) / len(w)
            if abs(mean_stress - args.stress) > args.stress_tolerance * args.stress:
                continue
        return i
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--window", type=float, default=0.02)
    ap.add_argument("--fraction", type=float, default=0.25)
    ap.add_argument("--window-fraction", type=float, default=0.0, help="window at least this x elapsed time")
    ap.add_argument("--stress-tolerance", type=float, default=0.02)
    ap.add_argument("--stress", type=float, default=14e3)
    ap.add_argument("--specific-ke", type=float, default=1e-5)  # J/kg
    args = ap.parse_args()
    radii = []
    with open(os.path.join(args.run, "exports", "loose.csv")) as f:
        for r in csv.DictReader(f):
            radii.append(float(r.get("radius") or r.get("r")))
    mass = sum(2650.0 * 4.0 / 3.0 * math.pi * r ** 3 for r in radii)
    stages = [os.path.join(args.run, "loose")] + sorted(glob.glob(os.path.join(args.run, "compact", "mu_*")))
    print(f"rule: |trend over max({args.window} s, {args.window_fraction} t)| x t < {args.fraction} x core SE, "
          f"specific KE < {args.specific_ke} J/kg, platen stress within {100 * args.stress_tolerance} %")
    print("| stage | stop (s) | core porosity at stop | last 0.1 s mean | loss / SE | largest excursion after / SE |")
    print("|---|---|---|---|---|---|")
    for d in stages:
        if not os.path.exists(os.path.join(d, "series.csv")):
            continue
        s = load(os.path.join(d, "series.csv"))
        i = stop_time(s, args, mass, "platen_stress" in s)
        name = os.path.basename(d)
        if i is None:
            print(f"| {name} | never | | | | |")
            continue
        t, p, se = s["time"], s["core_porosity"], s["core_porosity_se"]
        tail = [p[k] for k in range(len(t)) if t[k] >= t[-1] - 0.1]
        end = sum(tail) / len(tail)
        excursion = max(abs(p[k] - p[i]) for k in range(i, len(t)))
        print(f"| {name} | {t[i]:.3f} | {p[i]:.4f} +- {se[i]:.4f} | {end:.4f} | {(end - p[i]) / se[i]:+.2f} "
              f"| {excursion / se[i]:.2f} |")


if __name__ == "__main__":
    main()
