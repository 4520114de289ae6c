#!/usr/bin/env python3
"""Side-by-side table of the gradings' runs (summary.json of each), as Markdown.

    python3 scripts/studies/gradings/table.py OUT_ROOT
"""
import json
import pathlib
import sys

PAPER = {"U153": "0.4016 - 0.0634 exp(-6.008 mu_c), R2 0.997",
         "A": "0.3763 - 0.0619 exp(-5.647 mu_c), R2 0.996",
         "B": "0.3658 - 0.0620 exp(-5.520 mu_c), R2 0.996",
         "C": "0.3439 - 0.0602 exp(-4.879 mu_c), R2 0.988"}


def pm(value, error, digits=4):
    if error is None:
        return f"{value:.{digits}f}"
    return f"{value:.{digits}f} +- {error:.{digits}f}"


def partial(run):
    """What a run still going has: its loose and, when done, densest state."""
    def state(stage):
        path = run / stage / "result.json"
        if not path.exists():
            return None
        r = json.loads(path.read_text())
        return {"porosity": r["porosity_for_dr"], "porosity_standard_error": r["porosity_for_dr_standard_error"],
                "wall_seconds": r["wall_seconds"]}
    loose = state("loose")
    summary = {"case": json.loads((run / "resolved_config.json").read_text())["case"]["name"] + " (running)",
               "particles": json.loads((run / "loose" / "grading.json").read_text())["particles"],
               "loose": loose, "wall_seconds": {"deposit": loose["wall_seconds"]}, "threads": 1}
    dense = state("compact/mu_0.000000")
    if dense:
        summary["dense"] = dense
    return summary


def expected_unexplained(sweep):
    """The 1 - R2 that noise of the reported size leaves after a 3-parameter fit of n points."""
    n = [r["porosity"] for r in sweep]
    se = [r["porosity_standard_error"] for r in sweep]
    mean = sum(n) / len(n)
    sst = sum((v - mean) ** 2 for v in n)
    return (len(n) - 3) / len(n) * sum(e * e for e in se) / sst


def cell(fn):
    """A cell, or "running" where the run has not got there yet."""
    def safe(s, g):
        try:
            return fn(s, g)
        except (KeyError, TypeError, IndexError):
            return "running"
    return safe


def main(root):
    root = pathlib.Path(root)
    rows = {}
    for g in PAPER:
        path = root / g / "summary.json"
        if path.exists():
            rows[g] = json.loads(path.read_text())
        elif (root / g / "loose" / "result.json").exists():
            rows[g] = partial(root / g)
    gradings = list(rows)
    print("| | " + " | ".join(gradings) + " |")
    print("|---" * (len(gradings) + 1) + "|")

    def line(label, fn):
        print(f"| {label} | " + " | ".join(cell(fn)(rows[g], g) for g in gradings) + " |")

    def grading_stats(s, g):
        gj = root / g / "loose" / "grading.json"
        st = json.loads(gj.read_text())["sample"] if gj.exists() else None
        return f"{st['cu']:.2f}" if st else "n/a"

    line("case", lambda s, g: s["case"])
    line("Cu of the spheres drawn", grading_stats)
    line("spheres", lambda s, g: str(s["particles"]))
    line("n_max (loose core)", lambda s, g: pm(s["loose"]["porosity"], s["loose"]["porosity_standard_error"]))
    line("n_min (densest core, mu_c = 0)",
         lambda s, g: pm(s["dense"]["porosity"], s["dense"]["porosity_standard_error"]))
    line("n_max - n_min", lambda s, g: f"{s['loose']['porosity'] - s['dense']['porosity']:.4f}")
    line("fit n = a - b exp(-c mu_c) (errors)",
         lambda s, g: "{:.4f} ({:.4f}) - {:.4f} ({:.4f}) exp(-{:.2f} ({:.2f}) mu_c)".format(
             s["fit"]["a"], s["fit"]["a_standard_error"], s["fit"]["b"], s["fit"]["b_standard_error"],
             s["fit"]["c"], s["fit"]["c_standard_error"]))
    line("R2; chi2 / dof", lambda s, g: f"{s['fit']['r2']:.4f}; {s['fit']['chi2']:.2f} / {s['fit']['dof']}")
    line("1 - R2 the errors alone give, (n - 3) sum(se^2) / (n sum((n_k - mean)^2))",
         lambda s, g: f"{expected_unexplained(s['sweep']):.3f}")
    line("paper's fit", lambda s, g: PAPER[g])
    line("CN fit CN = a + b exp(-c mu_c); R2",
         lambda s, g: "{:.3f} + {:.3f} exp(-{:.2f} mu_c); {:.4f}".format(
             s["cn_fit"]["a"], s["cn_fit"]["b"], s["cn_fit"]["c"], s["cn_fit"]["r2"]))
    line("CN at mu_c = 0 / 0.8",
         lambda s, g: f"{s['sweep'][0]['cn']:.2f} / {s['sweep'][-1]['cn']:.2f}")
    line("Dr requested / reached",
         lambda s, g: "{} / {}".format(s["target"]["dr_requested"],
                                       pm(s["target"]["dr_achieved"], s["target"]["dr_standard_error"], 3))
         if "target" in s else "n/a")
    line("compactions after the sweep",
         lambda s, g: str(s["target"]["compactions_after_sweep"]) if "target" in s else "n/a")
    line("resolution of one compaction (Dr)",
         lambda s, g: f"{s['target']['dr_resolution']:.3f}" if "target" in s else "n/a")
    line("wall time (s): deposit / sweep (sum) / target",
         lambda s, g: "{:.0f} / {:.0f} / {:.0f}".format(s["wall_seconds"].get("deposit", 0),
                                                      s["wall_seconds"].get("sweep_cpu_wall_sum", 0),
                                                      s["wall_seconds"].get("target_iterations", 0)))
    line("threads", lambda s, g: str(s["threads"]))


if __name__ == "__main__":
    main(sys.argv[1])
