#!/usr/bin/python3
"""The core porosity's standard error by several estimators, against the scatter over seeds.

    python3 scripts/studies/core_error_estimators.py runs/seeds/seed_*/loose/result.json

Each result.json holds the core's sub-block porosities (x fastest, then y, then z). Estimators:
  plain      batch means: sd(blocks) / sqrt(K), the blocks taken as independent
  detrend_z  the same on the residuals of a straight line in height (K - 2 degrees of freedom)
  detrend    residuals of a plane a + b x + c y + d z (K - 4 degrees of freedom)
The truth they are held against is the spread of the core porosity over the seeds.
"""
import json
import math
import statistics
import sys

import numpy as np


def blocks_of(path):
    core = json.load(open(path))["analysis"]["core"]
    nx, ny, nz = core["blocks"]
    b = np.array(core["block_porosity"], dtype=float)
    k = np.arange(b.size)
    x, y, z = k % nx, (k // nx) % ny, k // (nx * ny)
    return core["porosity"], b, np.column_stack([x, y, z]).astype(float), (nx, ny, nz)


def residual_se(b, design):
    """Standard error of the mean from the residuals of a least-squares fit on `design`."""
    coef, *_ = np.linalg.lstsq(design, b, rcond=None)
    resid = b - design @ coef
    dof = b.size - design.shape[1]
    return math.sqrt((resid @ resid) / dof / b.size)


def estimators(b, xyz, layout):
    ones = np.ones((b.size, 1))
    out = {"plain": residual_se(b, ones)}
    if layout[2] > 1:
        out["detrend_z"] = residual_se(b, np.column_stack([ones, xyz[:, 2]]))
    used = [a for a in range(3) if layout[a] > 1]
    out["detrend"] = residual_se(b, np.column_stack([ones] + [xyz[:, a] for a in used]))
    return out


def main(paths):
    values, per = [], {}
    for p in paths:
        value, b, xyz, layout = blocks_of(p)
        values.append(value)
        for name, se in estimators(b, xyz, layout).items():
            per.setdefault(name, []).append(se)
        print(f"{p}: n = {value:.4f}, blocks {layout}, " +
              ", ".join(f"{k} {v[-1]:.4f}" for k, v in per.items()))
    scatter = statistics.stdev(values)
    n = len(values)
    # 90 % interval of the ratio rms(estimate) / true sd from the chi-square of the scatter (n - 1 dof)
    lo_q, hi_q = {8: (2.733, 15.507), 9: (3.325, 16.919)}.get(n - 1, (math.nan, math.nan))
    print(f"scatter over {n} seeds: {scatter:.4f}")
    for name, ses in per.items():
        rms = math.sqrt(sum(s * s for s in ses) / len(ses))
        ratio = rms / scatter
        lo = ratio * math.sqrt(lo_q / (n - 1))
        hi = ratio * math.sqrt(hi_q / (n - 1))
        print(f"  {name:10s} rms {rms:.4f}  ratio to the scatter {ratio:.2f} (90 % interval {lo:.2f}-{hi:.2f})")


if __name__ == "__main__":
    main(sys.argv[1:])
