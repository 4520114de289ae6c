#!/usr/bin/env python3
"""The tables of docs/paper.md, from docs/data/paper/ only (scripts/paper/make.sh runs it).

    tables.py DOC OUT GP

Reads DOC (docs/paper.md), replaces the text between each pair of lines
    <!-- begin NAME: scripts/paper/make.sh writes this block from docs/data/paper/ -->
    <!-- end NAME -->
with the block NAME made from the data, and writes the result to OUT. GP gets the numbers the
gnuplot scripts draw (the paper's fits, drpack's fits, the fit of the sphere's readings), as
gnuplot assignments. Only the standard library: no numpy.

Differences are drpack - paper. "in drpack's errors" divides by drpack's error of that measure:
the core's standard error (its sub-blocks), or for the measurement sphere the spread of its
reading over 256 positions in the same bed. The paper gives no error bars; where its number is
one reading of its sphere, "combined" adds in quadrature the scatter such a reading has in
drpack's bed (drpack's sphere spread in the same state). "beyond the noise": |difference| at
least 2 errors (the combined one where there is one); 1 to 2: not resolved; below 1: no.
"""
import math
import re
import sys
from pathlib import Path

DATA = Path(__file__).resolve().parents[2] / "docs" / "data" / "paper"


# ---------------------------------------------------------------- reading

def read_kv(name):
    out = {}
    for line in (DATA / name).read_text().splitlines():
        if not line or line.startswith("#"):
            continue
        parts = line.split("\t")
        out[parts[0]] = number(parts[1]) if len(parts) > 1 else ""
    return out


def number(s):
    try:
        return float(s)
    except ValueError:
        return s


def read_dat(name):
    cols, rows = [], []
    for line in (DATA / name).read_text().splitlines():
        if line.startswith("# columns:"):
            cols = line[len("# columns:"):].split()
        elif line and not line.startswith("#"):
            rows.append([number(x) for x in line.split()])
    return [dict(zip(cols, r)) for r in rows]


def exists(name):
    return (DATA / name).exists()


def source_of(*names):
    """The files a block is made from, as a line for the doc."""
    return "Data: " + ", ".join(f"[`{n}`](data/paper/{n})" for n in names) + " (each file's header names its source, commit and run)."


# ---------------------------------------------------------------- numbers

def f(x, digits=4):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.{digits}f}"


def pm(x, e, digits=4):
    return f"{f(x, digits)} +- {f(e, digits)}" if e is not None else f(x, digits)


def verdict(r):
    if r is None:
        return "-"
    r = abs(r)
    return "no" if r < 1 else ("not resolved" if r < 2 else "yes")


def compare(quantity, measure, paper, drpack, err=None, paper_noise=None, digits=4, paper_text=None):
    """One row: quantity | measure | paper | drpack +- err | difference | / err | / combined | beyond noise."""
    d = drpack - paper if paper is not None and drpack is not None else None
    r = d / err if d is not None and err else None
    comb = math.hypot(err, paper_noise) if err and paper_noise else None
    rc = d / comb if d is not None and comb else None
    return (f"| {quantity} | {measure} | {paper_text or f(paper, digits)} | {pm(drpack, err, digits)} | "
            f"{f(d, digits)} | {f(r, 1) if r is not None else '-'} | {f(rc, 1) if rc is not None else '-'} | "
            f"{verdict(rc if rc is not None else r)} |")


HEAD = ("| quantity | drpack's measure | paper | drpack +- error | drpack - paper | in drpack's errors | "
        "combined | beyond the noise? |\n|---|---|---|---|---|---|---|---|")


def dr_of(nmax, nmin, n):
    """Eq. (9)."""
    return (nmax - n) * (1 - nmin) / ((nmax - nmin) * (1 - n))


def dr_error(nmax, nmin, n, s_max, s_min, s_n, h=1e-6):
    """Dr's error from independent errors of its three porosities (first order)."""
    g = [(dr_of(nmax + h, nmin, n) - dr_of(nmax - h, nmin, n)) / (2 * h),
         (dr_of(nmax, nmin + h, n) - dr_of(nmax, nmin - h, n)) / (2 * h),
         (dr_of(nmax, nmin, n + h) - dr_of(nmax, nmin, n - h)) / (2 * h)]
    return math.sqrt((g[0] * s_max) ** 2 + (g[1] * s_min) ** 2 + (g[2] * s_n) ** 2)


def fit_exp(mu, y, sign=-1.0):
    """y = a + sign b exp(-c mu) by unweighted least squares (c by golden section, a and b linear);
    errors s2 (J'J)^-1 with s2 = RSS / (k - 3). Returns a, b, c, their errors, R2."""
    k = len(mu)

    def ab(c):
        e = [math.exp(-c * m) for m in mu]
        se, see = sum(e), sum(x * x for x in e)
        sy, sey = sum(y), sum(x * v for x, v in zip(e, y))
        det = k * see - se * se
        a = (sy * see - se * sey) / det
        bb = (k * sey - se * sy) / det
        return a, sign * bb, sum((v - a - bb * x) ** 2 for v, x in zip(y, e))

    lo, hi, steps = math.log(0.1), math.log(100.0), 400
    grid = [lo + (hi - lo) * i / steps for i in range(steps + 1)]
    best = min(grid, key=lambda t: ab(math.exp(t))[2])
    left, right = best - (hi - lo) / steps, best + (hi - lo) / steps
    g = (math.sqrt(5) - 1) / 2
    for _ in range(100):
        x1, x2 = right - g * (right - left), left + g * (right - left)
        if ab(math.exp(x1))[2] < ab(math.exp(x2))[2]:
            right = x2
        else:
            left = x1
    c = math.exp((left + right) / 2)
    a, b, rss = ab(c)
    jac = [[1.0, sign * math.exp(-c * m), -sign * b * m * math.exp(-c * m)] for m in mu]
    mat = [[sum(row[p] * row[q] for row in jac) for q in range(3)] for p in range(3)]
    inv = inverse3(mat)
    s2 = rss / (k - 3)
    mean = sum(y) / k
    r2 = 1 - rss / sum((v - mean) ** 2 for v in y)
    return a, b, c, math.sqrt(inv[0][0] * s2), math.sqrt(inv[1][1] * s2), math.sqrt(inv[2][2] * s2), r2


def inverse3(m):
    (a, b, c), (d, e, f_), (g, h, i) = m
    det = a * (e * i - f_ * h) - b * (d * i - f_ * g) + c * (d * h - e * g)
    return [[(e * i - f_ * h) / det, (c * h - b * i) / det, (b * f_ - c * e) / det],
            [(f_ * g - d * i) / det, (a * i - c * g) / det, (c * d - a * f_) / det],
            [(d * h - e * g) / det, (b * g - a * h) / det, (a * e - b * d) / det]]


def passing_size(curve, percent):
    """The size at PERCENT passing, interpolated in log size."""
    for lo, hi in zip(curve, curve[1:]):
        if lo["percent_passing"] <= percent <= hi["percent_passing"]:
            t = (percent - lo["percent_passing"]) / (hi["percent_passing"] - lo["percent_passing"])
            return math.exp(math.log(lo["size_mm"]) + t * (math.log(hi["size_mm"]) - math.log(lo["size_mm"])))
    raise ValueError(f"no size at {percent} % passing")


# ---------------------------------------------------------------- the blocks

P = read_kv("paper_values.tsv")
U = read_kv("u153_full.tsv")
SWEEP = read_dat("u153_full_sweep.dat")
SPHERE_FIT = fit_exp([r["mu_c"] for r in SWEEP], [r["sphere_porosity"] for r in SWEEP])
T = read_kv("results_text.tsv")


def block_table1():
    m = read_kv("parameters.tsv")
    rows = [("box (mm)", "box_mm"), ("porosity at placement", "initial_porosity"), ("spheres", "particles"),
            ("initial speed, downward (m/s)", "initial_speed_m_s"), ("particle density (kg/m3)", "density_kg_m3"),
            ("particle-particle K_n (N/m)", "particle_kn_N_m"), ("particle-particle K_s (N/m)", "particle_ks_N_m"),
            ("particle-particle friction", "particle_friction"), ("particle-wall K_n (N/m)", "wall_kn_N_m"),
            ("particle-wall K_s (N/m)", "wall_ks_N_m"), ("particle-wall friction", "wall_friction"),
            ("contact damping, normal", "damping_normal"), ("contact damping, shear", "damping_shear"),
            ("contact gap counted in CN (x d_min)", "contact_gap_dmin"), ("Cu of the grading", "cu"),
            ("measurement sphere centre (mm)", "sphere_centre_mm"), ("platen stress in QVC (kPa)", "surcharge_kPa")]
    out = ["| parameter | paper | drpack | difference |", "|---|---|---|---|"]
    for label, key in rows:
        p, d = P[key], m[key]
        if isinstance(p, float) and isinstance(d, float):
            diff = "the same" if abs(p - d) <= 1e-9 * max(abs(p), 1) else f"{100 * (d - p) / p:+.1f} %"
            ps, ds = f"{p:g}", f"{d:g}"
        else:
            diff = "the same" if str(p) == str(d) else "differs"
            ps, ds = str(p), str(d)
        out.append(f"| {label} | {ps} | {ds} | {diff} |")
    out.append(f"| time step (s) | not given | {T['time_step_s_physics6']:g} (physics version {int(m['physics_version'])}) | |")
    return "\n".join(out) + "\n\n" + source_of("paper_values.tsv", "parameters.tsv", "results_text.tsv")


def block_table2():
    runs = read_dat("u153_repeat.dat")
    out = ["| run | paper: porosity | paper: CN | paper: dry density (g/cm3) | drpack: porosity (sphere) | "
           "drpack: CN (sphere) | drpack: dry density (g/cm3) | drpack: spheres |", "|---|---|---|---|---|---|---|---|"]
    for k, r in enumerate(runs, 1):
        out.append(f"| {k} (seed {int(r['seed'])}) | {P[f'table2_porosity_{k}']:.3f} | {P[f'table2_cn_{k}']:.3f} | "
                   f"{P[f'table2_dry_density_{k}']:.3f} | {r['sphere_porosity']:.4f} | {r['sphere_cn']:.2f} | "
                   f"{r['dry_density_g_cm3']:.3f} | {int(r['particles'])} |")
    rho = [r["dry_density_g_cm3"] for r in runs]
    n = [r["sphere_porosity"] for r in runs]
    mean_n = sum(n) / len(n)
    sd_n = math.sqrt(sum((x - mean_n) ** 2 for x in n) / (len(n) - 1))
    p_n = [P[f"table2_porosity_{k}"] for k in (1, 2, 3)]
    p_mean = sum(p_n) / 3
    spread = U["loose_sphere_spread"]
    expected_range = 1.693 * 2.65 * spread  # mean range of 3 normal readings: 1.693 sd
    out += ["", HEAD,
            compare("largest dry-density difference of the 3 runs (g/cm3)", "sphere, 3 seeds",
                    P["table2_max_dry_density_difference"], max(rho) - min(rho), digits=3),
            compare("mean loose porosity of the 3 runs", "sphere, 3 seeds (error: their scatter / sqrt 3)", p_mean,
                    mean_n, sd_n / math.sqrt(3), sd_n / math.sqrt(3)),
            compare(f"loose porosity, seed 1, physics version {int(U['physics_version'])}", "sphere (spread)", p_mean,
                    U["loose_sphere_porosity"], spread, spread / math.sqrt(3)),
            compare(f"loose porosity, seed 1, physics version {int(U['physics_version'])}", "core", p_mean,
                    U["loose_core_porosity"], U["loose_core_se"], spread / math.sqrt(3)),
            compare("mean loose CN of the 3 runs", "sphere, 3 seeds (no CN error measured)",
                    sum(P[f"table2_cn_{k}"] for k in (1, 2, 3)) / 3, sum(r["sphere_cn"] for r in runs) / 3, digits=2),
            "",
            f"GB/T 50123 allows {P['gbt50123_limit_g_cm3']:g} g/cm3 between parallel tests: the paper's runs differ by "
            f"{P['table2_max_dry_density_difference']:g}, drpack's by {max(rho) - min(rho):.3f}; both pass. "
            f"A {4.5:g} d_max sphere's reading scatters by {spread:.4f} in porosity over positions in drpack's loose bed "
            f"({2.65 * spread:.4f} g/cm3 in dry density); three independent readings then span {expected_range:.3f} g/cm3 "
            f"on average (1.693 times the scatter). The paper's mean porosity is compared with a combined error that adds "
            f"that scatter over sqrt 3 (its three readings).",
            "",
            f"CN over all particles, walls included, in the three beds of the run before physics version 4 (results_text.tsv): {T['old_loose_all_particles_cn_min']:.2f}-"
            f"{T['old_loose_all_particles_cn_max']:.2f} (the paper does not say over which particles its CN is counted).",
            "", source_of("paper_values.tsv", "u153_repeat.dat", "u153_full.tsv", "results_text.tsv")]
    return "\n".join(out)


def block_rev():
    rev = read_dat("u153_rev.dat")
    out = ["| sphere diameter / d_max | seed 1: porosity | seed 2 | seed 3 | mean +- scatter of the 3 | seed 1: CN | "
           "seed 1: centres inside |", "|---|---|---|---|---|---|---|"]
    for r in rev:
        v = [r["seed1_porosity"], r["seed2_porosity"], r["seed3_porosity"]]
        m = sum(v) / 3
        sd = math.sqrt(sum((x - m) ** 2 for x in v) / 2)
        out.append(f"| {r['diameter_dmax']:g} | {v[0]:.3f} | {v[1]:.3f} | {v[2]:.3f} | {m:.4f} +- {sd:.4f} | "
                   f"{r['seed1_cn']:.2f} | {int(r['seed1_centres'])} |")
    # Where each seed levels off: the smallest diameter from which on every reading stays within
    # 0.005 of that seed's 7.5 d_max reading.
    level = []
    for key in ("seed1_porosity", "seed2_porosity", "seed3_porosity"):
        last = rev[-1][key]
        d_ok = rev[-1]["diameter_dmax"]
        for r in reversed(rev):
            if abs(r[key] - last) > 0.005 + 1e-9:  # the readings have 3 decimals
                break
            d_ok = r["diameter_dmax"]
        level.append(d_ok)
    at45 = [r for r in rev if abs(r["diameter_dmax"] - 4.5) < 1e-9][0]
    m45 = sum(at45[k] for k in ("seed1_porosity", "seed2_porosity", "seed3_porosity")) / 3
    out += ["", f"The readings stay within 0.005 of the 7.5 d_max reading from {level[0]:g}, {level[1]:g} and "
            f"{level[2]:g} d_max on (seeds 1, 2, 3); the paper puts the REV above {P['rev_dmax']:g} d_max. "
            f"At 4.5 d_max the three seeds read {m45:.4f} on average against the paper's "
            f"{(P['table2_porosity_1'] + P['table2_porosity_2'] + P['table2_porosity_3']) / 3:.4f} (its Table 2).",
            "", source_of("u153_rev.dat", "paper_values.tsv")]
    return "\n".join(out)


def block_fig6():
    h = read_dat("u153_cn_histogram.dat")
    seeds = ["seed1", "seed2", "seed3"]
    out = ["| CN | " + " | ".join(s.replace("seed", "seed ") for s in seeds) + " |", "|---|---|---|---|"]
    for r in h:
        if any(r[s] for s in seeds):
            out.append(f"| {int(r['cn'])} | " + " | ".join(str(int(r[s])) for s in seeds) + " |")
    summary = []
    for s in seeds:
        total = sum(r[s] for r in h)
        present = [int(r["cn"]) for r in h if r[s] > 0]
        share = sum(r[s] for r in h if 4 <= r["cn"] <= 6) / total
        summary.append(f"{s.replace('seed', 'seed ')}: {int(total)} spheres, CN {min(present)} to {max(present)}, "
                       f"{100 * share:.0f} % at 4-6")
    out += ["", "; ".join(summary) + f". The paper: smallest CN {int(P['fig6_cn_min'])}, most at 4, 5 and 6, "
            f"some up to {int(P['fig6_cn_max'])} (its text; the figure's counts are not given).",
            "", source_of("u153_cn_histogram.dat", "paper_values.tsv")]
    return "\n".join(out)


def block_fig7():
    fits = read_dat("u153_cn_size_fits.dat")
    out = ["| seed | CN = A exp(B d/d_min): A | B | R2 | paper's R2 |", "|---|---|---|---|---|"]
    for r in fits:
        out.append(f"| {int(r['seed'])} | {r['A']:.3f} | {r['B']:.3f} | {r['r2']:.3f} | {P['fig7_r2']:.3f} |")
    out += ["", "The paper's coefficients are in its figure only, so only R2 can be set beside drpack's. No error is "
            "measured for R2.", "", source_of("u153_cn_size_fits.dat", "paper_values.tsv")]
    return "\n".join(out)


def block_fig8():
    d = read_kv("densest_reduced.tsv")
    out = [HEAD,
           compare("vibration table: porosity, last second", "core, reduced box 5 x 5 x 15 cm", P["vibration_porosity"],
                   d["vibration_last_second_core_porosity"], d["vibration_last_second_core_se"], U["dense_sphere_spread"]),
           compare("QVC mu_c = 0, same loose state", "core, reduced box", P["qvc0_porosity"], d["qvc0_core_porosity"],
                   d["qvc0_core_se"], U["dense_sphere_spread"]),
           compare("table - QVC", "core, reduced box (combined error of the two)",
                   P["vibration_porosity"] - P["qvc0_porosity"], d["table_minus_qvc"],
                   abs(d["table_minus_qvc"] / d["table_minus_qvc_combined_errors"]), math.sqrt(2) * U["dense_sphere_spread"]),
           compare("vibration table: CN, last second", "measurement sphere (no CN error measured)", P["vibration_cn"],
                   d["vibration_last_second_sphere_cn"], digits=2),
           f"| simulated time | {'stop rule' if str(d['vibration_converged']) == 'True' else 'max_time (the stop rule off)'} | "
           f"about {P['vibration_time_s']:g} s | {d['vibration_simulated_s']:.2f} s | | | | |",
           f"| core porosity's trend over the last 5 s (per s) | reduced box, fit to the half-second means | | "
           f"{d['vibration_trend_last_5s_per_s']:.2e} +- {d['vibration_trend_se_per_s']:.1e} | | | | |",
           f"| platen stress, last second (kPa) | cycle means | {P['surcharge_kPa']:g} | "
           f"{d['vibration_last_second_platen_kPa']:.2f} | | | | |"]
    if exists("densest_full.tsv"):
        g = read_kv("densest_full.tsv")
        out += [compare("vibration table: porosity, last second", "core, full box", P["vibration_porosity"],
                        g["vibration_last_second_core_porosity"], g["vibration_last_second_core_se"], U["dense_sphere_spread"]),
                compare("table - QVC", "core, full box", P["vibration_porosity"] - P["qvc0_porosity"],
                        g["table_minus_qvc"], abs(g["table_minus_qvc"] / g["table_minus_qvc_combined_errors"]),
                        math.sqrt(2) * U["dense_sphere_spread"]),
                compare("vibration table: CN, last second", "measurement sphere, full box (no CN error measured)",
                        P["vibration_cn"], g["vibration_last_second_sphere_cn"], digits=2),
                f"| simulated time | full box: max_time (its stop rule had not held) | about {P['vibration_time_s']:g} s | "
                f"{g['vibration_simulated_s']:.2f} s | | | | |",
                f"| core porosity's trend over the last 5 s (per s) | full box, fit to the half-second means | | "
                f"{g['vibration_trend_last_5s_per_s']:.2e} +- {g['vibration_trend_se_per_s']:.1e} | | | | |",
                f"| platen stress, last second (kPa) | full box, cycle means | {P['surcharge_kPa']:g} | "
                f"{g['vibration_last_second_platen_kPa']:.2f} | | | | |"]
        files = ["densest_reduced.tsv", "densest_full.tsv"]
    else:
        out += ["", "**The full box has no committed table run yet**: the rows above are the reduced box's."]
        files = ["densest_reduced.tsv"]
    out += ["", source_of(*files, "paper_values.tsv")]
    return "\n".join(out)


def block_fig9():
    d = read_kv("densest_reduced.tsv")
    run_on = read_dat("u153_full_mu0_run_on.dat")
    t_end = run_on[-1]["time"]
    last = [r["core_porosity"] for r in run_on if r["time"] >= t_end - 0.1]
    out = [HEAD,
           compare("QVC mu_c = 0: porosity", "core, full box", P["qvc0_porosity"], U["dense_core_porosity"],
                   U["dense_core_se"], U["dense_sphere_spread"]),
           compare("QVC mu_c = 0: porosity", "sphere, full box (spread)", P["qvc0_porosity"], U["dense_sphere_porosity"],
                   U["dense_sphere_spread"], U["dense_sphere_spread"]),
           compare("QVC mu_c = 0: porosity", "core, reduced box", P["qvc0_porosity"], d["qvc0_core_porosity"],
                   d["qvc0_core_se"], U["dense_sphere_spread"]),
           compare("QVC mu_c = 0: CN", "sphere, full box (no CN error measured)", P["qvc0_cn"], U["dense_sphere_cn"], digits=2),
           compare("QVC mu_c = 0: CN", "core, full box", P["qvc0_cn"], U["dense_core_cn"], digits=2),
           f"| simulated time to steady | stop rule | about {P['qvc0_time_s']:g} s | {U['dense_simulated_s']:.3f} s | | | | |",
           "",
           f"Run on past its stop (physics version 4, the full box): the core moved from {run_on[0]['core_porosity']:.6f} at "
           f"{run_on[0]['time']:.3f} s to a mean of {sum(last) / len(last):.6f} over {t_end - 0.1:.2f}-{t_end:.2f} s, "
           f"{(sum(last) / len(last) - run_on[0]['core_porosity']) / run_on[0]['core_porosity_se']:+.2f} of its error.",
           "", source_of("u153_full.tsv", "densest_reduced.tsv", "u153_full_mu0_run_on.dat", "paper_values.tsv")]
    return "\n".join(out)


def fit_compare(label, measure, paper_key, a, b, c, sa, sb, sc, r2, digits=4, paper_noise=(None, None, None)):
    return [compare(f"{label}: a", measure, P[f"{paper_key}_a"], a, sa, paper_noise[0], digits=digits),
            compare(f"{label}: b", measure, P[f"{paper_key}_b"], b, sb, paper_noise[1], digits=digits),
            compare(f"{label}: c", measure, P[f"{paper_key}_c"], c, sc, paper_noise[2], digits=2),
            f"| {label}: R2 | {measure} | {P[f'{paper_key}_r2']:.3f} | {r2:.4f} | {r2 - P[f'{paper_key}_r2']:+.4f} | | | |"]


def block_fig10():
    a, b, c = P["eq7_a"], P["eq7_b"], P["eq7_c"]
    out = ["| mu_c | paper eq. (7) | drpack core +- error | drpack - eq. (7) | in drpack's errors | drpack sphere | "
           "sphere - eq. (7) |", "|---|---|---|---|---|---|---|"]
    for r in SWEEP:
        p = a - b * math.exp(-c * r["mu_c"])
        out.append(f"| {r['mu_c']:g} | {p:.4f} | {pm(r['core_porosity'], r['core_se'])} | {r['core_porosity'] - p:+.4f} | "
                   f"{(r['core_porosity'] - p) / r['core_se']:+.1f} | {r['sphere_porosity']:.4f} | "
                   f"{r['sphere_porosity'] - p:+.4f} |")
    sa, sb, sc, ea, eb, ec, r2s = SPHERE_FIT
    out += ["", HEAD]
    out += fit_compare("n = a - b exp(-c mu_c)", "core, weighted fit (drpack)", "eq7", U["fit_a"], U["fit_b"], U["fit_c"],
                       U["fit_a_standard_error"], U["fit_b_standard_error"], U["fit_c_standard_error"], U["fit_r2"],
                       paper_noise=(ea, eb, ec))
    out += fit_compare("n = a - b exp(-c mu_c)", "sphere, unweighted fit (this script)", "eq7", sa, sb, sc, ea, eb, ec, r2s,
                       paper_noise=(ea, eb, ec))
    out += ["", f"drpack's core fit: chi2 / dof {U['fit_chi2']:.2f} / {int(U['fit_dof'])}. The sphere's fit is computed "
            f"here (scripts/paper/tables.py) from the sweep's sphere readings, unweighted, its errors from the residuals "
            f"({len(SWEEP) - 3} degrees of freedom); drpack does not report it. The paper's fit has no errors. Its points "
            f"are readings of one sphere, so the combined column gives it the errors of drpack's sphere fit "
            f"({ea:.4f}, {eb:.4f}, {ec:.2f}).",
            "", source_of("u153_full_sweep.dat", "u153_full.tsv", "paper_values.tsv")]
    return "\n".join(out)


def block_fig11():
    a, b, c = P["eq8_a"], P["eq8_b"], P["eq8_c"]
    out = ["| mu_c | paper eq. (8) | drpack CN (core) | drpack - eq. (8) |", "|---|---|---|---|"]
    for r in SWEEP:
        p = a + b * math.exp(-c * r["mu_c"])
        out.append(f"| {r['mu_c']:g} | {p:.3f} | {r['core_cn']:.3f} | {r['core_cn'] - p:+.3f} |")
    out += ["", HEAD]
    out += fit_compare("CN = a + b exp(-c mu_c)", "core, unweighted fit (drpack)", "eq8", U["cn_fit_a"], U["cn_fit_b"],
                       U["cn_fit_c"], U["cn_fit_a_standard_error"], U["cn_fit_b_standard_error"],
                       U["cn_fit_c_standard_error"], U["cn_fit_r2"], digits=3)
    out += ["", "No error is measured for a single CN; the fit's errors come from its residuals.",
            "", source_of("u153_full_sweep.dat", "u153_full.tsv", "paper_values.tsv")]
    return "\n".join(out)


def block_fig12():
    if not exists("u153_sweep_cn_histogram.dat"):
        return ("**No measurement in docs/data/paper/ yet.** The CN histogram of each sweep state is in a run's "
                "`compact/mu_*/result.json` (analysis.measurement_sphere.cn_histogram), but no full-box run's stage "
                "files are committed. `scripts/paper/run.sh` collects them into `u153_sweep_cn_histogram.dat`.")
    h = read_dat("u153_sweep_cn_histogram.dat")
    mus = [k for k in h[0] if k.startswith("mu_")]
    out = ["| CN | " + " | ".join(m.replace("mu_", "mu_c ") for m in mus) + " |", "|" + "---|" * (len(mus) + 1)]
    for r in h:
        if any(r[m] for m in mus):
            out.append(f"| {int(r['cn'])} | " + " | ".join(str(int(r[m])) for m in mus) + " |")
    return "\n".join(out) + "\n\nThe paper: as mu_c falls, CN 3 and 4 become rarer and CN 6 to 12 commoner (its text).\n\n" + \
        "![Fig. 12](figures/paper_fig12_cn_distribution.png)\n\n" + source_of("u153_sweep_cn_histogram.dat")


def block_fig13():
    if not exists("u153_cn_size_dense.dat"):
        return ("**No measurement in docs/data/paper/ yet.** CN against d/d_min at mu_c = 0 is in a run's "
                "`compact/mu_0.000000/result.json` (analysis.cn_vs_size), but no full-box run's stage files are "
                "committed. `scripts/paper/run.sh` collects it into `u153_cn_size_dense.dat`. The paper gives no "
                "number for this figure (its fit is in the picture only).")
    head = [l for l in (DATA / "u153_cn_size_dense.dat").read_text().splitlines() if l.startswith("# Fig. 13")]
    rows = read_dat("u153_cn_size_dense.dat")
    out = ["| d/d_min | mean CN | spheres | in the fit |", "|---|---|---|---|"]
    out += [f"| {r['d_ratio_mid']:.3f} | {r['mean_cn']:.3f} | {int(r['particles'])} | {'yes' if r['used_in_fit'] else 'no'} |"
            for r in rows]
    return ((head[0][2:] if head else "") + "\n\n" + "\n".join(out) + "\n\n" +
            "![Fig. 13](figures/paper_fig13_cn_size_dense.png)\n\n" + source_of("u153_cn_size_dense.dat"))


def block_eq9():
    nmax_p, nmin_p = P["n_max"], P["n_min"]
    # Solve eq. (9) for n directly: Dr (nmax - nmin)(1 - n) = (nmax - n)(1 - nmin).
    k = P["target_dr"] * (nmax_p - nmin_p)
    n_asked_p = (nmax_p * (1 - nmin_p) - k) / ((1 - nmin_p) - k)
    mu_p = -math.log((P["eq7_a"] - P["target_porosity_asked"]) / P["eq7_b"]) / P["eq7_c"]
    out = [HEAD,
           compare("n_max (loose)", "core", nmax_p, U["loose_core_porosity"], U["loose_core_se"], U["loose_sphere_spread"]),
           compare("n_max (loose)", "sphere (spread)", nmax_p, U["loose_sphere_porosity"], U["loose_sphere_spread"],
                   U["loose_sphere_spread"]),
           compare("n_min (QVC mu_c = 0)", "core", nmin_p, U["dense_core_porosity"], U["dense_core_se"],
                   U["dense_sphere_spread"]),
           compare("n_min (QVC mu_c = 0)", "sphere (spread)", nmin_p, U["dense_sphere_porosity"], U["dense_sphere_spread"],
                   U["dense_sphere_spread"]),
           compare("n_max - n_min", "core", nmax_p - nmin_p, U["loose_core_porosity"] - U["dense_core_porosity"],
                   math.sqrt(U["loose_core_se"] ** 2 + U["dense_core_se"] ** 2
                             - 2 * U["loose_dense_correlation"] * U["loose_core_se"] * U["dense_core_se"]),
                   math.hypot(U["loose_sphere_spread"], U["dense_sphere_spread"])),
           compare("n asked for Dr 0.8 (eq. 9)", "core", P["target_porosity_asked"], U["target_porosity_requested"],
                   paper_text=f"{P['target_porosity_asked']:.3f} (eq. 9 gives {n_asked_p:.4f})"),
           compare("mu_c from the fit's inverse", "core fit (no error computed)", P["target_mu_c"], U["target_mu_c_from_fit"],
                   paper_text=f"{P['target_mu_c']:.3f} (eq. 7 gives {mu_p:.4f})"),
           "", "n_max - n_min: drpack's error uses the blocks' correlation of the two states "
           f"({U['loose_dense_correlation']:.2f}); the combined error adds the two sphere spreads.",
           "", source_of("u153_full.tsv", "paper_values.tsv")]
    return "\n".join(out)


def block_table3():
    nmax_p, nmin_p, n_p = P["n_max"], P["n_min"], P["target_porosity"]
    dr_p = dr_of(nmax_p, nmin_p, n_p)
    s_p = dr_error(nmax_p, nmin_p, n_p, U["loose_sphere_spread"], U["dense_sphere_spread"], U["target_sphere_spread"])
    dr_s = dr_of(U["loose_sphere_porosity"], U["dense_sphere_porosity"], U["target_sphere_porosity"])
    s_s = dr_error(U["loose_sphere_porosity"], U["dense_sphere_porosity"], U["target_sphere_porosity"],
                   U["loose_sphere_spread"], U["dense_sphere_spread"], U["target_sphere_spread"])
    out = [HEAD,
           compare("target: porosity reached", "core", n_p, U["target_porosity"], U["target_porosity_se"],
                   U["target_sphere_spread"]),
           compare("target: porosity reached - asked", "core", n_p - P["target_porosity_asked"],
                   U["target_porosity"] - U["target_porosity_requested"], U["target_porosity_se"], U["target_sphere_spread"]),
           compare("target: Dr reached (eq. 9)", "core", dr_p, U["target_dr"], U["target_dr_se"], s_p, digits=3,
                   paper_text=f"{dr_p:.3f} (eq. 9 on 0.408, 0.338, 0.357)"),
           compare("target: Dr reached (eq. 9)", "sphere (spreads)", dr_p, dr_s, s_s, s_p, digits=3),
           compare("target: Dr reached - 0.8", "core", dr_p - P["target_dr"], U["target_dr"] - U["target_dr_requested"],
                   U["target_dr_se"], s_p, digits=3),
           compare("target: CN", "core (no CN error measured)", P["target_cn"], U["target_cn"], digits=3),
           compare("target: CN - the CN fit's prediction", "core", P["target_cn"] - P["target_cn_eq8"],
                   U["target_cn"] - U["target_cn_predicted_by_fit"], digits=3),
           f"| compactions after the sweep | | 1 (the fit's inverse, no loop) | {int(U['target_compactions'])} "
           f"(closed loop, tolerance {U['target_tolerance']:g}) | | | | |",
           "", f"The paper's Dr error in the combined column ({s_p:.3f}) is what its three sphere readings would scatter "
           f"by if its sphere scattered as drpack's does in the same states (spreads {U['loose_sphere_spread']:.4f}, "
           f"{U['dense_sphere_spread']:.4f}, {U['target_sphere_spread']:.4f}), propagated through eq. (9). "
           f"One compaction resolves Dr to {U['target_dr_resolution']:.3f} on drpack's core. The paper's Dr is not in "
           f"its text; eq. (9) on its 0.408, 0.338 and 0.357 gives {dr_p:.3f}, the porosity ratio (n_max - n) / "
           f"(n_max - n_min) {(nmax_p - n_p) / (nmax_p - nmin_p):.3f}.",
           "", source_of("u153_full.tsv", "paper_values.tsv")]
    return "\n".join(out)


def block_fig14():
    out = ["| grading | d_min - d_max (mm) | Cu of the curve drpack requests | Cu of the spheres drawn (reduced box) | "
           "paper |", "|---|---|---|---|---|"]
    for g in ("U153", "A", "B", "C"):
        curve = read_dat(f"grading_curve_{g}.dat")
        cu = passing_size(curve, 60) / passing_size(curve, 10)
        paper = f"Cu {P['cu']:g}" if g == "U153" else "a picture only"
        out.append(f"| {g} | {curve[0]['size_mm']:g} - {curve[-1]['size_mm']:g} | {cu:.2f} | "
                   f"{T[f'drawn_cu_{g}_reduced']:.2f} | {paper} |")
    out += ["", "Cu = d60 / d10, interpolated in log size on the curve's points. The curves A, B and C are the "
            "project's reconstructions (../shared/reference/README.md): the paper gives its Fig. 14 as a picture, "
            "so there are no paper points to set on them.",
            "", source_of(*(f"grading_curve_{g}.dat" for g in ("U153", "A", "B", "C")), "results_text.tsv")]
    return "\n".join(out)


def block_fig15():
    out = [HEAD]
    files = []
    for g in ("A", "B", "C"):
        for box in ("full", "reduced"):
            name = f"gradings_{box}_{g}.tsv"
            if not exists(name):
                continue
            files.append(name)
            s = read_kv(name)
            where = "core, full box 10 x 10 x 30 cm" if box == "full" else f"core, reduced box ({int(s['particles'])} spheres)"
            out += fit_compare(f"{g}: n = a - b exp(-c mu_c)", where, g, s["fit_a"], s["fit_b"], s["fit_c"],
                               s["fit_a_standard_error"], s["fit_b_standard_error"], s["fit_c_standard_error"], s["fit_r2"],
                               paper_noise=SPHERE_FIT[3:6])
    out += ["", "| grading | box | spheres | n_max (core) | n_min (core) | Dr 0.8 reached | compactions after the sweep |",
            "|---|---|---|---|---|---|---|"]
    for g in ("A", "B", "C"):
        for box in ("full", "reduced"):
            name = f"gradings_{box}_{g}.tsv"
            if exists(name):
                s = read_kv(name)
                out.append(f"| {g} | {box} | {int(s['particles'])} | {pm(s['loose_core_porosity'], s['loose_core_se'])} | "
                           f"{pm(s['dense_core_porosity'], s['dense_core_se'])} | {pm(s['target_dr'], s['target_dr_se'], 3)} | "
                           f"{int(s['target_compactions'])} |")
        if g == "A" and not exists("gradings_full_A.tsv"):
            out.append(f"| A | full, loose state only | {int(T['A_full_particles'])} | "
                       f"{pm(T['A_full_loose_core_porosity'], T['A_full_loose_core_se'])} | not run | not run | |")
        elif not exists(f"gradings_full_{g}.tsv"):
            out.append(f"| {g} | full | | not run | not run | not run | |")
    out += ["", f"combined: the paper's fits are given the errors of drpack's fit to its own sphere's readings in U153's "
            f"full box ({SPHERE_FIT[3]:.4f}, {SPHERE_FIT[4]:.4f}, {SPHERE_FIT[5]:.2f}; Fig. 10). The paper does not "
            f"describe its spheres for A, B and C, so this is a rough scale only.",
            "", "The paper gives only the fits for A, B and C (no n_max, n_min or target).",
            "", source_of(*files, "results_text.tsv", "paper_values.tsv")]
    return "\n".join(out)


BLOCKS = {"table1": block_table1, "table2": block_table2, "rev": block_rev, "fig6": block_fig6, "fig7": block_fig7,
          "fig8": block_fig8, "fig9": block_fig9, "fig10": block_fig10, "fig11": block_fig11, "fig12": block_fig12,
          "fig13": block_fig13, "eq9": block_eq9, "table3": block_table3, "fig14": block_fig14, "fig15": block_fig15}


def gnuplot_numbers():
    """The numbers the figures draw, as gnuplot assignments."""
    v = {f"p_{k}": P[k] for k in ("eq7_a", "eq7_b", "eq7_c", "eq8_a", "eq8_b", "eq8_c", "vibration_porosity",
                                 "qvc0_porosity", "qvc0_time_s", "vibration_time_s", "rev_dmax", "fig6_cn_min",
                                 "fig6_cn_max", "A_a", "A_b", "A_c", "B_a", "B_b", "B_c", "C_a", "C_b", "C_c")}
    for k in (1, 2, 3):
        v[f"p_table2_n{k}"] = P[f"table2_porosity_{k}"]
        v[f"p_table2_cn{k}"] = P[f"table2_cn_{k}"]
    v.update({f"d_{k}": U[k] for k in ("fit_a", "fit_b", "fit_c", "cn_fit_a", "cn_fit_b", "cn_fit_c", "dense_core_porosity",
                                       "dense_core_se", "dense_simulated_s", "dense_sphere_porosity")})
    v.update({"s_fit_a": SPHERE_FIT[0], "s_fit_b": SPHERE_FIT[1], "s_fit_c": SPHERE_FIT[2]})
    d = read_kv("densest_reduced.tsv")
    v["d_reduced_qvc0"] = d["qvc0_core_porosity"]
    v["d_full_qvc0"] = read_kv("densest_full.tsv")["qvc0_core_porosity"] if exists("densest_full.tsv") else float("nan")
    for k, r in enumerate(read_dat("u153_cn_size_fits.dat"), 1):
        v[f"d_cnsize_A{k}"], v[f"d_cnsize_B{k}"] = r["A"], r["B"]
    for g in ("A", "B", "C"):
        for box in ("reduced", "full"):
            name = f"gradings_{box}_{g}.tsv"
            if exists(name):
                s = read_kv(name)
                for c in "abc":
                    v[f"g_{box}_{g}_{c}"] = s[f"fit_{c}"]
    return "".join(f"{k} = {float(x)!r}\n" for k, x in sorted(v.items()))


def main(doc, out, gp):
    text = Path(doc).read_text()
    pattern = re.compile(r"(<!-- begin (\w+): [^\n]*-->\n)(.*?)(<!-- end \2 -->)", re.S)
    seen = []

    def replace(m):
        name = m.group(2)
        if name not in BLOCKS:
            sys.exit(f"tables.py: {doc} has a block '{name}' that no generator makes")
        seen.append(name)
        return m.group(1) + BLOCKS[name]().rstrip() + "\n" + m.group(4)

    new = pattern.sub(replace, text)
    missing = sorted(set(BLOCKS) - set(seen))
    if missing:
        sys.exit(f"tables.py: {doc} lacks the blocks {', '.join(missing)}")
    Path(out).write_text(new)
    Path(gp).write_text(gnuplot_numbers())


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
