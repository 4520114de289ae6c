#!/usr/bin/env python3
"""Issue #30's data from a run of scripts/studies/densest/run.sh: the vibration table's cycle means and
half-second windows (the paper's Fig. 8) and QVC mu_c = 0 over time (Fig. 9), on the core.

    cycle_means.py RUN_DIR PREFIX      -> PREFIX_vibration_cycles.csv, PREFIX_vibration_windows.csv,
                                          PREFIX_qvc_series.csv, PREFIX_summary.json

A cycle's platen stress is the mean over every step of that cycle (the stop rule's accumulator,
series column interval_platen_stress); its core porosity and CN are the means of the series'
samples in it (four a cycle). A window's porosity error is the core's own (its sub-blocks'
spread, averaged over the window): time averaging does not shrink the spatial scatter of one
specimen. The difference between the table and QVC is given in combined errors."""
import csv
import json
import math
import statistics
import sys
from pathlib import Path

WINDOW_S = 0.5


def read_series(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) for k, v in r.items()} for r in rows]


def cycle_means(rows, frequency):
    cycles = {}
    for r in rows:
        k = math.floor(r["time"] * frequency + 1e-9)
        cycles.setdefault(k, []).append(r)
    # Each check's stress mean stands in the rows after it: the value that a row carries first
    # is the mean of the cycle that ended at that check.
    stresses, last = [], None
    for r in rows:
        s = r.get("interval_platen_stress", float("nan"))
        if not math.isnan(s) and s != last:
            stresses.append(s)
            last = s
    out = []
    for k in sorted(cycles)[:-1]:  # the last cycle is not whole
        c = cycles[k]
        out.append({"cycle": k, "time_mid": (k + 0.5) / frequency,
                    "core_porosity": statistics.fmean(r["core_porosity"] for r in c),
                    "core_porosity_se": statistics.fmean(r["core_porosity_se"] for r in c),
                    "cn": statistics.fmean(r["cn"] for r in c),
                    "platen_stress": stresses[k] if k < len(stresses) else float("nan")})
    return out


def windows(cycles, frequency):
    per = round(WINDOW_S * frequency)
    out = []
    for start in range(0, len(cycles) - per + 1, per):
        w = cycles[start:start + per]
        stress = [c["platen_stress"] for c in w if not math.isnan(c["platen_stress"])]
        out.append({"t_from": w[0]["cycle"] / frequency, "t_to": (w[-1]["cycle"] + 1) / frequency,
                    "core_porosity": statistics.fmean(c["core_porosity"] for c in w),
                    "core_porosity_se": statistics.fmean(c["core_porosity_se"] for c in w),
                    "cn": statistics.fmean(c["cn"] for c in w),
                    "platen_stress_mean": statistics.fmean(stress) if stress else float("nan"),
                    "platen_stress_cycle_sd": statistics.stdev(stress) if len(stress) > 1 else float("nan")})
    return out


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def slope(points):
    """Least-squares slope of (t, n) and its standard error."""
    n = len(points)
    mt = statistics.fmean(t for t, _ in points)
    mp = statistics.fmean(p for _, p in points)
    sxx = sum((t - mt) ** 2 for t, _ in points)
    b = sum((t - mt) * (p - mp) for t, p in points) / sxx
    resid = sum((p - mp - b * (t - mt)) ** 2 for t, p in points)
    return b, math.sqrt(resid / (n - 2) / sxx) if n > 2 else float("nan")


def main(run, prefix):
    run, prefix = Path(run), Path(prefix)
    prefix.parent.mkdir(parents=True, exist_ok=True)
    case = json.loads((run / "resolved_config.json").read_text()) if (run / "resolved_config.json").exists() else {}
    frequency = case.get("vibration", {}).get("frequency", 60.0)
    vib = read_series(run / "vibration" / "series.csv")
    cycles = cycle_means(vib, frequency)
    wins = windows(cycles, frequency)
    write_csv(f"{prefix}_vibration_cycles.csv", cycles)
    write_csv(f"{prefix}_vibration_windows.csv", wins)
    qvc_rows = read_series(run / "compact" / "mu_0.000000" / "series.csv")
    write_csv(f"{prefix}_qvc_series.csv", [{k: r[k] for k in ("time", "core_porosity", "core_porosity_se", "cn",
                                                              "platen_stress")} for r in qvc_rows])
    qvc = json.loads((run / "compact" / "mu_0.000000" / "result.json").read_text())
    vib_result = json.loads((run / "vibration" / "result.json").read_text())
    last = wins[-2:]  # the last second
    n_vib = statistics.fmean(w["core_porosity"] for w in last)
    se_vib = statistics.fmean(w["core_porosity_se"] for w in last)
    cn_vib = statistics.fmean(w["cn"] for w in last)
    core = qvc["analysis"]["core"]
    n_qvc, se_qvc = core["porosity"], core["standard_error"]
    tail = [(w["t_from"], w["core_porosity"]) for w in wins if w["t_from"] >= wins[-1]["t_from"] - 5.0]
    trend, trend_se = slope(tail) if len(tail) > 2 else (float("nan"), float("nan"))
    smooth_file = run / "densest" / "qvc_smooth_walls" / "result.json"
    smooth = json.loads(smooth_file.read_text())["analysis"]["core"] if smooth_file.exists() else None
    summary = {
        "run": str(run),
        "vibration": {"simulated_s": vib_result["simulated_time_s"], "wall_s": vib_result["wall_seconds"],
                      "converged": vib_result["converged"],
                      "last_second": {"core_porosity": n_vib, "core_porosity_se": se_vib, "cn": cn_vib,
                                      "platen_stress_kPa": statistics.fmean(w["platen_stress_mean"] for w in last) / 1e3},
                      "trend_last_5s_per_s": trend, "trend_se_per_s": trend_se,
                      "windows_stress_kPa_range_after_1s": [min(w["platen_stress_mean"] for w in wins[2:]) / 1e3,
                                                            max(w["platen_stress_mean"] for w in wins[2:]) / 1e3]
                      if len(wins) > 2 else None},
        "qvc_mu0": {"core_porosity": n_qvc, "core_porosity_se": se_qvc, "cn": core["cn"],
                    "simulated_s": qvc["simulated_time_s"], "wall_s": qvc["wall_seconds"]},
        "qvc_mu0_smooth_walls": {"core_porosity": smooth["porosity"], "core_porosity_se": smooth["standard_error"],
                                 "cn": smooth["cn"]} if smooth else None,
        "difference": {"n_vibration_minus_qvc": n_vib - n_qvc,
                       "combined_errors": (n_vib - n_qvc) / math.hypot(se_vib, se_qvc),
                       "cn_vibration_minus_qvc": cn_vib - core["cn"]},
    }
    Path(f"{prefix}_summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
