"""drpack from Python, as a notebook would use it: run the quick case, plot n(mu_c) with its fit
and the target specimen's porosity profile, and measure a specimen from a LAMMPS dump.

    PYTHONPATH=build/python python3 examples/notebook.py [OUT] [DUMP]

OUT (default runs/quick) is reused: stages whose inputs are unchanged are not run again. DUMP is
a LAMMPS `dump custom ... id type x y z radius` file to measure; without one, the target specimen
is written as such a dump first, so the example runs on its own. Plots need matplotlib
(Debian python3-matplotlib); without it they are skipped.
"""
import pathlib
import sys

import numpy as np

import drpack

ROOT = pathlib.Path(__file__).resolve().parent.parent


def show_progress(p):
    # p.fraction is of the stage's max_time: stages usually converge well before it.
    print(f"\r{p.stage:<24} t = {p.time:6.3f} s  n = {p.porosity:.4f}", end="", flush=True)


def write_lammps_dump(path, positions, radii, box):
    """One frame as LAMMPS's `dump custom` writes it, standing in for a specimen from LAMMPS."""
    with open(path, "w") as f:
        f.write(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{len(radii)}\n")
        f.write("ITEM: BOX BOUNDS ff ff ff\n" + "".join(f"0 {l!r}\n" for l in box))
        f.write("ITEM: ATOMS id type x y z radius\n")
        for k, (p, r) in enumerate(zip(positions, radii), start=1):
            f.write(f"{k} 1 {p[0]!r} {p[1]!r} {p[2]!r} {r!r}\n")


def read_lammps_dump(path):
    """The last frame of a `dump custom` file with x y z radius columns: positions, radii, box."""
    lines = pathlib.Path(path).read_text().splitlines()
    start = max(k for k, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP"))
    frame = lines[start:]
    n = int(frame[frame.index("ITEM: NUMBER OF ATOMS") + 1])
    bounds = next(k for k, line in enumerate(frame) if line.startswith("ITEM: BOX BOUNDS"))
    lo_hi = np.array([[float(v) for v in frame[bounds + 1 + a].split()[:2]] for a in range(3)])
    header = next(k for k, line in enumerate(frame) if line.startswith("ITEM: ATOMS"))
    columns = frame[header].split()[2:]
    atoms = np.array([[float(v) for v in line.split()] for line in frame[header + 1 : header + 1 + n]])
    positions = atoms[:, [columns.index(c) for c in ("x", "y", "z")]] - lo_hi[:, 0]  # drpack's box starts at 0
    return positions, atoms[:, columns.index("radius")], tuple(lo_hi[:, 1] - lo_hi[:, 0])


def plot(summary, target):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (python3-matplotlib): plots skipped")
        return
    fig, (fit_ax, profile_ax) = plt.subplots(1, 2, figsize=(10, 4))
    mu = np.array([row["mu_c"] for row in summary.sweep])
    n = np.array([row["porosity"] for row in summary.sweep])
    n_err = np.array([row["porosity_standard_error"] or 0.0 for row in summary.sweep])
    curve = np.linspace(0.0, mu.max(), 200)
    fit_ax.errorbar(mu, n, yerr=n_err, fmt="o", label="QVC runs")
    f = summary.fit
    fit_ax.plot(curve, f(curve), label=f"n = {f.a:.4f} - {f.b:.4f} exp(-{f.c:.2f} mu_c), R2 = {f.r2:.4f}")
    fit_ax.set(xlabel="mu_c", ylabel="porosity n", title=summary.case)
    fit_ax.legend(fontsize="small")
    layers = target.height_profile  # from, to (m), porosity
    profile_ax.step(layers[:, 2], 0.5 * (layers[:, 0] + layers[:, 1]) * 1e3, where="mid")
    profile_ax.set(xlabel="porosity", ylabel="height, mm", title="target specimen: porosity profile")
    path = pathlib.Path(summary.out) / "notebook.png"
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"plots: {path}")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "runs" / "quick")
    case = drpack.Case.from_toml(str(ROOT / "examples" / "quick.toml"))
    summary = drpack.run(case, out, progress=show_progress)
    print()
    print(f"n_max = {summary.n_max:.4f} +- {summary.n_max_standard_error:.4f}, "
          f"n_min = {summary.n_min:.4f} +- {summary.n_min_standard_error:.4f}")
    print(f"Dr = {summary.dr_achieved:.3f} +- {summary.dr_standard_error:.3f} for {summary.dr_requested} asked")

    specimen = drpack.read_specimen(f"{out}/target/state.drpk")
    target = specimen.analyze(case.analysis)
    print(f"target: {len(specimen)} spheres, core n = {target.core_porosity:.4f} "
          f"+- {target.core_porosity_standard_error:.4f}, CN = {target.core_cn:.2f}")
    plot(summary, target)

    dump = sys.argv[2] if len(sys.argv) > 2 else f"{out}/target.dump"
    if len(sys.argv) <= 2:
        write_lammps_dump(dump, specimen.positions, specimen.radii, specimen.box)
    positions, radii, box = read_lammps_dump(dump)
    # A dump knows no platen: its top is the bed's free surface (pass platen=height if it had one).
    measured = drpack.analyze(positions, radii, box=box, settings=case.analysis)
    print(f"{dump}: core n = {measured.core_porosity:.4f} +- {measured.core_porosity_standard_error:.4f}, "
          f"sphere n = {measured.sphere_porosity:.4f}, mean CN = {measured.mean_cn:.2f}, "
          f"CN = {measured.cn_vs_size['a']:.2f} exp({measured.cn_vs_size['b']:.3f} d/d_min)")


if __name__ == "__main__":
    main()
