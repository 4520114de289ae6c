#!/usr/bin/env python3
"""Issue #30: window means of one column of a stage's series.csv (the porosity under shaking,
averaged over whole half-seconds or seconds), the last window's spread, and the least-squares
trend of the last windows' means with its standard error.

    series_means.py SERIES.csv COLUMN [--window S] [--last S] [--trend-over S]

--window: the windows' length, s (default 0.5). --last: also the mean and standard deviation of
the samples over the last S seconds of the series (default: one window). --trend-over: the trend
of the window means over the last S seconds (default 2; at least two windows), per s, with the
error of a straight-line fit (the windows taken as independent).
"""
import argparse
import csv
import math
import statistics


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("series")
    parser.add_argument("column")
    parser.add_argument("--window", type=float, default=0.5)
    parser.add_argument("--last", type=float)
    parser.add_argument("--trend-over", type=float, default=2.0)
    args = parser.parse_args()
    with open(args.series) as f:
        rows = [(float(r["time"]), float(r[args.column])) for r in csv.DictReader(f)]
    end = rows[-1][0]
    windows = []
    k = 0
    while (k + 1) * args.window <= end + 1e-9:
        values = [v for t, v in rows if k * args.window <= t < (k + 1) * args.window]
        if values:
            windows.append((k * args.window, statistics.mean(values)))
        k += 1
    print(f"t_from,t_to,mean_{args.column}")
    for t, m in windows:
        print(f"{t:g},{t + args.window:g},{m:.4f}")
    last = args.last or args.window
    tail = [v for t, v in rows if t >= end - last - 1e-9]
    print(f"# last {last:g} s: mean {statistics.mean(tail):.4f}, sd {statistics.stdev(tail):.4f}, {len(tail)} samples")
    if not windows:
        print("# trend: no whole window")
        return
    last_end = windows[-1][0] + args.window  # the last whole window's end
    fit = [(t + 0.5 * args.window, m) for t, m in windows if t >= last_end - args.trend_over - 1e-9]
    if len(fit) < 3:
        print("# trend: fewer than three windows")
        return
    mt = statistics.mean(t for t, _ in fit)
    mm = statistics.mean(m for _, m in fit)
    sxx = sum((t - mt) ** 2 for t, _ in fit)
    slope = sum((t - mt) * (m - mm) for t, m in fit) / sxx
    residual = sum((m - mm - slope * (t - mt)) ** 2 for t, m in fit) / (len(fit) - 2)
    print(f"# trend over the last {args.trend_over:g} s: {slope:.2e} +- {math.sqrt(residual / sxx):.1e} per s")


if __name__ == "__main__":
    main()
