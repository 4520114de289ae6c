#!/usr/bin/env python3
"""Writes docs/data/paper/ (the data behind docs/paper.md) from its sources.

    collect.py                  from the committed data (docs/data/..., examples/paper.toml,
                                data/grading-*.csv and docs/RESULTS.md at RESULTS_COMMIT)
    collect.py --runs ROOT      the same, then every file whose run scripts/paper/run.sh made under
                                ROOT is taken from that run instead (and the files only a run
                                has: Figs. 12 and 13, the full-box gradings)

Every file starts with '#' lines that name its source: the path, the commit that last changed it
(`git log -1 --format=%h -- PATH`), or for a run's output its folder and drpack commit, and the
command, code commit and machine of the run behind it. The paper's own numbers are in
paper_values.tsv, typed from its text. Only the standard library: no numpy.
"""
import argparse
import json
import math
import re
import subprocess
import sys
import tomllib
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
OUT = REPO / "docs" / "data" / "paper"
RESULTS_COMMIT = "83220a6"  # docs/RESULTS.md before it was rearranged: the text the numbers below are read from
VM = "the 2-core development VM (AMD EPYC, 2 cores, 24 GiB)"

# The runs behind the committed data, as docs/RESULTS.md (at RESULTS_COMMIT) gives them.
RUN_U153_FULL = ("`./build/drpack run examples/paper.toml -o DIR --threads 2` (fresh folder), code 88765cf, "
                 f"physics version 6, {VM}, otherwise idle, 2026-12-18, 16 min 34 s")
RUN_U153_OLD = ("`./build/drpack run examples/paper.toml -o runs/paper` with repeat_seeds = [2, 3], code 2c2d0c5 "
                "(seed 1 deposition), 41cbb83 (compactions), seeds 2 and 3 on 82ece1d/217aec2/877fa60 (physics before "
                f"version 4, the measurement sphere, the old stop rule), {VM}, shared, 2026-12-13/14")
RUN_DENSEST = ("`scripts/studies/densest/run.sh reduced 25 1 DIR` with vibration.resolved_fraction = 1e-12 (the table to 25 s), code 75ae169 (the table; the loose state and QVC reused from 37848c4, the same physics) and 8787106 (frictionless walls), "
               f"one thread each, {VM}, the other core busy (the fuzzers, then the full box's shake)")
RUN_DENSEST_FULL = ("`DRPACK=BINARY scripts/studies/densest/run.sh full 25 1 /work/runs/densest-full`, the binary of "
                    f"83220a6 (physics version 6), one thread, resumed over four sessions (2026-12-20/21), {VM}, "
                    "the other core busy; the table's wall time in the summary")
RUN_RUN_ON = ("`build/run_on_state examples/paper.toml runs/paper_v4/compact/mu_0.000000/state.drpk 0 0.4` "
              f"(scripts/studies/stop_rule/run_on_state.cpp, now scripts/studies/stop_rule/), code 9227cbc, physics version 4, 2 threads, {VM}")
RUN_GRADINGS = ("U153, A, B: `scripts/studies/gradings/run.sh /work/runs/g10 1` (now scripts/studies/gradings/run.sh), binary of 9473c87; C: `drpack run "
                "examples/grading_C.toml -o /work/runs/g9/C --threads 1`, binary of 57edba5 (resumed across "
                f"sessions); physics version 5, one thread each, {VM}, beside other work")
RUN_A_FULL = ("`drpack run examples/grading_A_full.toml -o /work/runs/full/A --threads 1`, binary of 9473c87, "
              f"the loose state only (the run was not finished; its checkpoint is not in the repository), {VM}")

MU_FMT = "mu_{:.6f}"


def git(*args):
    try:
        return subprocess.run(["git", *args], cwd=REPO, check=True, capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


def commit_of(path):
    """The commit that last changed PATH, and whether the working tree changes it."""
    c = git("log", "-1", "--format=%h", "--", str(path)) or "uncommitted"
    if git("status", "--porcelain", "--", str(path)):
        c += ", changed in the working tree"
    return c


def source_line(path):
    return f"source: {path} (commit {commit_of(path)}: git log -1 --format=%h -- {path})"


def write(name, header, body):
    """Writes OUT/name through a temporary file: '#' header lines, then the body."""
    OUT.mkdir(parents=True, exist_ok=True)
    text = "".join(f"# {h}\n" for h in [f"docs/data/paper/{name}", *header,
                                       "written by: python3 scripts/paper/collect.py"]) + body
    tmp = OUT / f".{name}.tmp"
    tmp.write_text(text)
    tmp.replace(OUT / name)


def kv(rows):
    """Key-value rows, tab-separated: key, value, note."""
    return "".join("\t".join(str(x) for x in r) + "\n" for r in rows)


def columns(names, rows):
    body = "# columns: " + " ".join(names) + "\n"
    for r in rows:
        body += " ".join(fmt(x) for x in r) + "\n"
    return body


def fmt(x):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "NaN"
    if isinstance(x, float):
        return f"{x:.10g}"
    return str(x)


# ---------------------------------------------------------------- the paper's numbers

PAPER = [
    # key, value, where in the paper
    ("box_mm", "100 x 100 x 300", "3.1 (1)"),
    ("initial_porosity", 0.8, "3.1 (1)"),
    ("particles", 14622, "3.1 (1)"),
    ("initial_speed_m_s", 0.8, "3.1 (2)"),
    ("density_kg_m3", 2650, "3, before Table 1"),
    ("particle_kn_N_m", 1.0e6, "Table 1"),
    ("particle_ks_N_m", 4.0e5, "Table 1"),
    ("particle_friction", 0.8, "Table 1"),
    ("wall_kn_N_m", 1.0e7, "Table 1"),
    ("wall_ks_N_m", 4.0e6, "Table 1"),
    ("wall_friction", 0.8, "Table 1"),
    ("damping_normal", 0.5, "Table 1, contact damping (its kind not stated)"),
    ("damping_shear", 0.5, "Table 1, contact damping (its kind not stated)"),
    ("contact_gap_dmin", 0.02, "2.2"),
    ("cu", 1.53, "3, Fig. 2"),
    ("sphere_centre_mm", "50, 50, 42.5", "3.1"),
    ("surcharge_kPa", 14, "3.2"),
    ("table2_porosity_1", 0.408, "Table 2"),
    ("table2_porosity_2", 0.408, "Table 2"),
    ("table2_porosity_3", 0.406, "Table 2"),
    ("table2_cn_1", 5.345, "Table 2"),
    ("table2_cn_2", 5.363, "Table 2"),
    ("table2_cn_3", 5.353, "Table 2"),
    ("table2_dry_density_1", 1.569, "3.1, text under Fig. 3"),
    ("table2_dry_density_2", 1.569, "3.1"),
    ("table2_dry_density_3", 1.574, "3.1"),
    ("table2_max_dry_density_difference", 0.005, "3.1"),
    ("gbt50123_limit_g_cm3", 0.03, "3.1, GB/T 50123-1999"),
    ("rev_dmax", 4.5, "4 (1): the REV's side must exceed 4.5 d_max"),
    ("fig6_cn_min", 3, "3.1, Fig. 6"),
    ("fig6_cn_max", 21, "3.1, Fig. 6"),
    ("fig7_r2", 0.987, "3.1, Fig. 7 (the fit's coefficients are in the figure only)"),
    ("fig7_bins", 10, "3.1: 10 equal size classes, classes under 10 particles left out"),
    ("vibration_porosity", 0.340, "3.2, Fig. 8"),
    ("vibration_cn", 6.69, "3.2, Fig. 8"),
    ("vibration_time_s", 25, "3.2, Fig. 8: stable after about 25 s"),
    ("vibration_amplitude_mm", 0.64, "3.2"),
    ("vibration_frequency_hz", 60, "3.2"),
    ("qvc0_porosity", 0.338, "3.2, Fig. 9"),
    ("qvc0_cn", 6.86, "3.2, Fig. 9"),
    ("qvc0_time_s", 2, "3.2, Fig. 9: stable after about 2 s"),
    ("eq7_a", 0.4016, "eq. (7)"),
    ("eq7_b", 0.0634, "eq. (7)"),
    ("eq7_c", 6.008, "eq. (7)"),
    ("eq7_r2", 0.997, "eq. (7)"),
    ("eq8_a", 5.392, "eq. (8)"),
    ("eq8_b", 1.471, "eq. (8)"),
    ("eq8_c", 5.750, "eq. (8)"),
    ("eq8_r2", 0.999, "eq. (8)"),
    ("n_max", 0.408, "3.4"),
    ("n_min", 0.338, "3.4"),
    ("target_dr", 0.8, "3.4"),
    ("target_porosity_asked", 0.353, "3.4, from eq. (9)"),
    ("target_mu_c", 0.044, "3.4, from eq. (7)"),
    ("target_porosity", 0.357, "3.4"),
    ("target_cn", 6.491, "3.4"),
    ("target_cn_eq8", 6.534, "3.4"),
    ("A_a", 0.3763, "3.5"), ("A_b", 0.0619, "3.5"), ("A_c", 5.647, "3.5"), ("A_r2", 0.996, "3.5"),
    ("B_a", 0.3658, "3.5"), ("B_b", 0.0620, "3.5"), ("B_c", 5.520, "3.5"), ("B_r2", 0.996, "3.5"),
    ("C_a", 0.3439, "3.5"), ("C_b", 0.0602, "3.5"), ("C_c", 4.879, "3.5"), ("C_r2", 0.988, "3.5"),
]


def paper_values():
    write("paper_values.tsv",
          ["the paper's numbers: Huang et al. (2015), Chinese Journal of Geotechnical Engineering 37(3):537-543, "
           "DOI 10.11779/CJGE201503019 (the project's copy: ../shared/paper/000_a8d2ea6f74fa4e62.txt)",
           "typed from its text and tables; where the paper has a figure only, the numbers its text quotes",
           "columns: key, value, where in the paper"],
          kv(PAPER))


# ---------------------------------------------------------------- committed sources

def load(path):
    return json.loads((REPO / path).read_text())


def parameters():
    toml_path = "examples/paper.toml"
    case = tomllib.loads((REPO / toml_path).read_text())
    s_path = "docs/data/vertex_closed_form/paper_summary.json"
    s = load(s_path)
    m = case["material"]
    box = case["container"]
    rows = [
        ("box_mm", f"{box['x_mm']:g} x {box['y_mm']:g} x {box['z_mm']:g}", toml_path),
        ("initial_porosity", case["placement"]["initial_porosity"], toml_path),
        ("particles", s["particles"], s_path),
        ("initial_speed_m_s", case["deposition"]["initial_speed"], toml_path),
        ("density_kg_m3", m["density"], toml_path),
        ("particle_kn_N_m", m["particle"]["kn"], toml_path),
        ("particle_ks_N_m", m["particle"]["ks"], toml_path),
        ("particle_friction", m["particle"]["friction"], toml_path),
        ("wall_kn_N_m", m["wall"]["kn"], toml_path),
        ("wall_ks_N_m", m["wall"]["ks"], toml_path),
        ("wall_friction", m["wall"]["friction"], toml_path),
        ("damping_normal", m["particle"]["damping_normal"], toml_path + ": critical damping ratio, viscous dashpot"),
        ("damping_shear", m["particle"]["damping_shear"], toml_path + ": critical damping ratio, viscous dashpot"),
        ("contact_gap_dmin", case.get("measurement", {}).get("cn_tolerance_dmin", 0.02),
         "the default of measurement.cn_tolerance_dmin (src/drpack/analysis/packing.hpp)"),
        ("cu", 1.525, "data/grading-U153.csv (the reconstruction); 1.523 drawn (docs/RESULTS.md)"),
        ("sphere_centre_mm", ", ".join(f"{v:g}" for v in case["measurement"]["centre_mm"]), toml_path),
        ("surcharge_kPa", case["compaction"]["stress_kPa"], toml_path),
        ("physics_version", s["physics_version"], s_path),
    ]
    write("parameters.tsv",
          ["Table 1 and the set-up as drpack runs the paper's case",
           source_line(toml_path), source_line(s_path) + " (the particle count)",
           "columns: key, value, where it comes from"],
          kv(rows))


def state_rows(prefix, st):
    return [
        (f"{prefix}_core_porosity", st["core_porosity"]),
        (f"{prefix}_core_se", st["core_porosity_standard_error"]),
        (f"{prefix}_sphere_porosity", st["sphere_porosity"]),
        (f"{prefix}_sphere_spread", st.get("sphere_porosity_spread")),
        (f"{prefix}_core_cn", st["core_cn"]),
        (f"{prefix}_sphere_cn", st["sphere_cn"]),
        (f"{prefix}_core_particles", st["core_particles"]),
        (f"{prefix}_simulated_s", st["simulated_time_s"]),
    ]


def fit_rows(prefix, f):
    return [(f"{prefix}_{k}", f.get(k)) for k in
            ("a", "a_standard_error", "b", "b_standard_error", "c", "c_standard_error", "r2", "chi2", "dof")]


def u153_full(s, src_lines, name="u153_full"):
    t = s["target"]
    rows = [("particles", s["particles"]), ("physics_version", s["physics_version"]),
            ("drpack_commit", s.get("drpack_commit", "88765cf (docs/RESULTS.md)")), ("threads", s["threads"])]
    rows += state_rows("loose", s["loose"]) + state_rows("dense", s["dense"])
    rows += state_rows("target", t["reequilibrated"] or t["specimen"])
    rows += [("loose_dense_correlation", s["loose_dense_correlation"])]
    rows += fit_rows("fit", s["fit"]) + fit_rows("cn_fit", s["cn_fit"])
    rows += [("target_dr_requested", t["dr_requested"]), ("target_porosity_requested", t["porosity_requested"]),
             ("target_mu_c_from_fit", t["mu_c_from_fit"]), ("target_mu_c", t["mu_c"]),
             ("target_porosity", t["porosity"]), ("target_porosity_se", t["porosity_standard_error"]),
             ("target_dr", t["dr_achieved"]), ("target_dr_se", t["dr_standard_error"]),
             ("target_cn", t["cn"]), ("target_cn_predicted_by_fit", t["cn_predicted_by_fit"]),
             ("target_compactions", t["compactions_after_sweep"]), ("target_tolerance", t["tolerance"]),
             ("target_dr_resolution", t["dr_resolution"])]
    rows += [(f"wall_{k}_s", v) for k, v in sorted(s["wall_seconds"].items())]
    write(f"{name}.tsv", ["the paper's case (U153, full box 10 x 10 x 30 cm): states, fits, target; "
                          "core = drpack's Dr measure, sphere = the paper's 4.5 d_max sphere at (50, 50, 42.5) mm; "
                          "sphere_spread = the spread of its reading over 256 positions",
                          *src_lines, "columns: key, value"], kv(rows))
    sweep = [(r["mu_c"], r["porosity"], r["porosity_standard_error"], r["sphere_porosity"], r["cn"],
              r["dr"], r["dr_standard_error"], r["simulated_time_s"], r["wall_seconds"]) for r in s["sweep"]]
    write(f"{name}_sweep.dat", ["the paper's case, full box: the QVC sweep (Figs. 10 and 11)", *src_lines],
          columns(["mu_c", "core_porosity", "core_se", "sphere_porosity", "core_cn", "dr", "dr_se",
                   "simulated_s", "wall_s"], sweep))


def u153_repeat_committed():
    path = "docs/data/paper_summary.json"
    s = load(path)
    runs = [(r["seed"], r["porosity"], r["cn"], r["dry_density_g_cm3"], r["particles"], r["wall_seconds"])
            for r in s["repeatability"]["runs"]]
    write("u153_repeat.dat",
          ["Table 2: the loose state of the paper's case with seeds 1, 2, 3, in the 4.5 d_max sphere at (50, 50, 42.5) mm",
           source_line(path), f"run: {RUN_U153_OLD}"],
          columns(["seed", "sphere_porosity", "sphere_cn", "dry_density_g_cm3", "particles", "wall_s"], runs))


def results_text(keep_u153=False):
    """The numbers only docs/RESULTS.md holds, read from its text at RESULTS_COMMIT (but for the
    U153 files, with `keep_u153`)."""
    text = git("show", f"{RESULTS_COMMIT}:docs/RESULTS.md")
    if not text:
        sys.exit(f"collect.py: cannot read docs/RESULTS.md at {RESULTS_COMMIT} (git show)")
    flat = re.sub(r"\s+", " ", text)

    def find(pattern):
        m = re.search(pattern, flat)
        if not m:
            sys.exit(f"collect.py: docs/RESULTS.md at {RESULTS_COMMIT} no longer says: {pattern}")
        return m

    def numbers(s):
        return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?", s)]

    src = f"source: docs/RESULTS.md at {RESULTS_COMMIT} (git show {RESULTS_COMMIT}:docs/RESULTS.md), section"
    # REV (Figs. 4 and 5): seed 1 in detail, seeds 2 and 3 porosity only.
    m = find(r"Loose REV \(diameter / d_max: porosity, CN, centres inside\): (.*?)\. Above")
    seed1 = [numbers(part) for part in m.group(1).split(" - ")]
    m = find(r"REV of seeds 2 and 3 \(porosity at 1\.0 \.\.\. 7\.5 d_max\): (.*?) and (.*?):")
    s2, s3 = numbers(m.group(1)), numbers(m.group(2))
    if not (len(seed1) == len(s2) == len(s3) == 14):
        sys.exit("collect.py: the REV lists in docs/RESULTS.md do not have 14 diameters each")
    rows = [(d, n, cn, k, n2, n3) for (d, n, cn, k), n2, n3 in zip(seed1, s2, s3)]
    head = ["Figs. 4 and 5: the loose state's porosity and CN in spheres of 1.0 ... 7.5 d_max at (50, 50, 42.5) mm",
            f"{src} 'Full box (10 x 10 x 30 cm): the paper's case'", f"run: {RUN_U153_OLD}"]
    if not keep_u153:
        write("u153_rev.dat", head, columns(["diameter_dmax", "seed1_porosity", "seed1_cn", "seed1_centres",
                                             "seed2_porosity", "seed3_porosity"], rows))
    # CN histograms (Fig. 6).
    h1 = numbers(find(r"Loose CN histogram \(4\.5 d_max sphere, CN 0\.\.12\): (.*?):").group(1))
    m = find(r"CN histograms \(CN 0\.\.12\) of seeds 2 and 3: (.*?) and (.*?)\. REV")
    h2, h3 = numbers(m.group(1)), numbers(m.group(2))
    width = max(len(h1), len(h2), len(h3))
    rows = [(k, *(int(h[k]) if k < len(h) else 0 for h in (h1, h2, h3))) for k in range(width)]
    head[0] = "Fig. 6: the loose state's CN histogram, particles with their centre in the 4.5 d_max sphere"
    if not keep_u153:
        write("u153_cn_histogram.dat", head, columns(["cn", "seed1", "seed2", "seed3"], rows))
    # CN against size (Fig. 7): the fits per seed.
    m = find(r"seed 1 A ([\d.]+), B ([\d.]+), R2 ([\d.]+); seed 2 ([\d.]+), ([\d.]+), ([\d.]+); "
             r"seed 3 ([\d.]+), ([\d.]+), ([\d.]+)\.")
    v = [float(x) for x in m.groups()]
    rows = [(1, *v[0:3]), (2, *v[3:6]), (3, *v[6:9])]
    head[0] = ("Fig. 7: CN against d/d_min in the loose state, the fit CN = A exp(B d/d_min) per seed "
               "(10 equal size classes, classes under 10 particles left out)")
    if not keep_u153:
        write("u153_cn_size_fits.dat", head, columns(["seed", "A", "B", "r2"], rows))
    # Scalars.
    vib = find(r"\| vibration table, 0\.64 mm, 60 Hz, 14 kPa \(riding dead weight\), to its stop rule \| "
               r"([\d.]+) \+- ([\d.]+) \(last second's cycle means: ([\d.]+) \+- ([\d.]+)\) \| ([\d.]+)")
    cu = numbers(find(r"\| Cu of the spheres drawn \|([^|]+\|[^|]+\|[^|]+\|[^|]+)\|").group(1))
    a_full = find(r"`examples/grading_A_full\.toml` has ([\d ]+) spheres.*?\*\*n_max ([\d.]+) \+- ([\d.]+)\*\* "
                  r"after ([\d.]+) s simulated \(([\d ]+) s of one thread\)")
    dt = find(r"and ([\d.e-]+) s \(0\.8, the wall dashpots centred\) from version 6")
    cn_all = find(r"Over all particles \(walls included\) CN is ([\d.]+)-([\d.]+)")
    old_core = find(r"The full-box loose core is ([\d.]+) \+- ([\d.]+)\. The paper's sphere at \(50, 50, 42\.5\) mm "
                    r"reads ([\d.]+) in this bed\. The same sphere at 400 random places reads ([\d.]+) \+- ([\d.]+)")
    rows = [
        ("vibration_reduced_end_core_porosity", vib.group(1), "section 'The densest state' (issue #30)"),
        ("vibration_reduced_end_core_se", vib.group(2), "the same"),
        ("vibration_reduced_end_core_cn", vib.group(5), "the same: the end state, mid-shake"),
        ("drawn_cu_U153_reduced", cu[0], "section 3.5 table, the spheres drawn in the reduced boxes"),
        ("drawn_cu_A_reduced", cu[1], "the same"),
        ("drawn_cu_B_reduced", cu[2], "the same"),
        ("drawn_cu_C_reduced", cu[3], "the same"),
        ("A_full_particles", a_full.group(1).replace(" ", ""), f"section 3.5, 'The full boxes'; run: {RUN_A_FULL}"),
        ("A_full_loose_core_porosity", a_full.group(2), "the same"),
        ("A_full_loose_core_se", a_full.group(3), "the same"),
        ("A_full_loose_simulated_s", a_full.group(4), "the same"),
        ("A_full_loose_wall_s", a_full.group(5).replace(" ", ""), "the same, one thread"),
        ("time_step_s_physics6", dt.group(1), "the opening: 0.8 of the single-contact limit"),
        ("old_loose_all_particles_cn_min", cn_all.group(1),
         "section 'Full box (10 x 10 x 30 cm): the paper's case': CN over all particles, walls included, 3 seeds"),
        ("old_loose_all_particles_cn_max", cn_all.group(2), "the same"),
        ("old_seed1_loose_core_porosity", old_core.group(1),
         "section 'The wall layer': the full-box loose bed bench/data/u153_full_settled.csv (code a9a46e3), whose sphere reads 0.3882 as Table 2's seed 1 does"),
        ("old_seed1_loose_core_se", old_core.group(2), "the same"),
        ("old_seed1_loose_sphere_porosity", old_core.group(3), "the same: the paper's sphere in that bed"),
        ("old_seed1_sphere_400_places_mean", old_core.group(4), "the same: the sphere at 400 random places"),
        ("old_seed1_sphere_400_places_sd", old_core.group(5), "the same"),
    ]
    write("results_text.tsv", ["numbers docs/RESULTS.md gives in its text only",
                               f"source: docs/RESULTS.md at {RESULTS_COMMIT} (git show {RESULTS_COMMIT}:docs/RESULTS.md)",
                               "columns: key, value, section and run"], kv(rows))


def densest_committed():
    for box, title, run in (("reduced", "the reduced box (5 x 5 x 15 cm, U153)", RUN_DENSEST),
                            ("full", "the full box (10 x 10 x 30 cm, U153)", RUN_DENSEST_FULL)):
        prefix = f"docs/data/densest/{box}"  # written by scripts/studies/densest/run.sh
        if box == "full" and not (REPO / (prefix + "_summary.json")).exists():
            continue
        densest_box(box, prefix, title, f"run: {run}")


def densest_box(box, prefix, title, run):
    s = load(prefix + "_summary.json")
    v, q, w = s["vibration"], s["qvc_mu0"], s["qvc_mu0_smooth_walls"]
    rows = [("vibration_simulated_s", v["simulated_s"]), ("vibration_wall_s", v["wall_s"]),
            ("vibration_converged", v["converged"]),
            ("vibration_last_second_core_porosity", v["last_second"]["core_porosity"]),
            ("vibration_last_second_core_se", v["last_second"]["core_porosity_se"]),
            ("vibration_last_second_sphere_cn", v["last_second"]["cn"]),
            ("vibration_last_second_platen_kPa", v["last_second"]["platen_stress_kPa"]),
            ("vibration_trend_last_5s_per_s", v["trend_last_5s_per_s"]), ("vibration_trend_se_per_s", v["trend_se_per_s"]),
            ("vibration_window_stress_min_kPa", v["windows_stress_kPa_range_after_1s"][0]),
            ("vibration_window_stress_max_kPa", v["windows_stress_kPa_range_after_1s"][1]),
            ("qvc0_core_porosity", q["core_porosity"]), ("qvc0_core_se", q["core_porosity_se"]),
            ("qvc0_core_cn", q["cn"]), ("qvc0_simulated_s", q["simulated_s"]), ("qvc0_wall_s", q["wall_s"]),
            ("qvc0_smooth_walls_core_porosity", w["core_porosity"]), ("qvc0_smooth_walls_core_se", w["core_porosity_se"]),
            ("table_minus_qvc", s["difference"]["n_vibration_minus_qvc"]),
            ("table_minus_qvc_combined_errors", s["difference"]["combined_errors"])]
    write(f"densest_{box}.tsv", [f"Figs. 8 and 9 in {title}: the vibration table at 14 kPa "
                                 "and QVC mu_c = 0 from one loose state, core", source_line(prefix + "_summary.json"),
                                 run, "columns: key, value"], kv(rows))
    for part, name, what in (("vibration_windows", f"densest_{box}_windows.dat", "the table's half-second windows"),
                             ("vibration_cycles", f"densest_{box}_cycles.dat", "the table's cycle means"),
                             ("qvc_series", f"densest_{box}_qvc.dat", "QVC mu_c = 0 against time")):
        csv_copy(f"{prefix}_{part}.csv", name, [f"Figs. 8-9, {box} box: {what} (core; cn is the measurement "
                                                f"sphere's; stress in Pa)", source_line(f"{prefix}_{part}.csv"), run])


def mu0_run_on_committed():
    csv_copy("docs/data/paper_mu0_run_on.csv", "u153_full_mu0_run_on.dat",
             ["Fig. 9, full box: QVC mu_c = 0 run on for 0.4 s after its stop rule (core; stress in Pa)",
              source_line("docs/data/paper_mu0_run_on.csv"), f"run: {RUN_RUN_ON}"])


def csv_copy(path, name, header):
    lines = (REPO / path).read_text().splitlines()
    cols = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:] if line.strip()]
    write(name, header, columns(cols, rows))


def gradings_committed():
    for g in ("U153", "A", "B", "C"):
        path = f"docs/data/gradings/summary_{g}.json"
        gradings_summary(load(path), f"gradings_reduced_{g}", [source_line(path), f"run: {RUN_GRADINGS}"],
                         f"grading {g}, reduced box")
        csv = f"data/grading-{g}.csv"
        csv_copy(csv, f"grading_curve_{g}.dat",
                 [f"Fig. 14: grading {g} as drpack requests it (the project's reconstruction; the paper's curves "
                  "are a picture, not numbers)", source_line(csv)])


def gradings_summary(s, name, src_lines, what):
    rows = [("case", s["case"]), ("particles", s["particles"]), ("physics_version", s["physics_version"]),
            ("drpack_commit", s.get("drpack_commit", "see the run line")), ("threads", s["threads"])]
    rows += [("loose_core_porosity", s["loose"]["core_porosity"]),
             ("loose_core_se", s["loose"]["core_porosity_standard_error"]),
             ("dense_core_porosity", s["dense"]["core_porosity"]),
             ("dense_core_se", s["dense"]["core_porosity_standard_error"])]
    rows += fit_rows("fit", s["fit"]) + fit_rows("cn_fit", s["cn_fit"])
    t = s.get("target")
    if t:
        rows += [("target_dr", t["dr_achieved"]), ("target_dr_se", t["dr_standard_error"]),
                 ("target_compactions", t["compactions_after_sweep"]), ("target_mu_c", t["mu_c"])]
    rows += [(f"wall_{k}_s", v) for k, v in sorted(s["wall_seconds"].items())]
    write(f"{name}.tsv", [f"Fig. 15: {what}: states and fits on the core", *src_lines, "columns: key, value"], kv(rows))
    sweep = [(r["mu_c"], r["porosity"], r["porosity_standard_error"], r["sphere_porosity"], r["cn"]) for r in s["sweep"]]
    write(f"{name}_sweep.dat", [f"Fig. 15: {what}: the QVC sweep", *src_lines],
          columns(["mu_c", "core_porosity", "core_se", "sphere_porosity", "core_cn"], sweep))


def u153_from_a_run():
    """The U153 files came from a run of scripts/paper/run.sh (its summary is committed, its stages'
    files are not): the committed data would put older numbers in their place, so they are kept."""
    if not (OUT / "runs" / "u153.json").exists():
        return False
    print("collect.py: the U153 files are kept as scripts/paper/run.sh's run wrote them (docs/data/paper/runs/"
          "u153.json); only --runs with that run's folder rewrites them", file=sys.stderr)
    return True


def committed():
    paper_values()
    parameters()
    keep_u153 = u153_from_a_run()
    if not keep_u153:
        path = "docs/data/vertex_closed_form/paper_summary.json"
        u153_full(load(path), [source_line(path), f"run: {RUN_U153_FULL}"])
        u153_repeat_committed()
    results_text(keep_u153)
    densest_committed()
    mu0_run_on_committed()
    gradings_committed()


# ---------------------------------------------------------------- a run of scripts/paper/run.sh

def run_line(root, sub):
    times = root / "times.txt"
    line = ""
    if times.exists():
        for t in times.read_text().splitlines():
            if t.startswith(sub + " "):
                line = t[len(sub) + 1:]
    return f"run: scripts/paper/run.sh {root}: {sub} ({line or 'no wall time recorded'}), {VM}"


def complete(path, keys=("fit", "cn_fit", "target")):
    """A run's summary once its sweep and target are done (drpack writes it part-way too)."""
    if not path.exists():
        return None
    s = json.loads(path.read_text())
    missing = [k for k in keys if not s.get(k)]
    if missing:
        print(f"collect.py: {path} has no {', '.join(missing)} yet: left out", file=sys.stderr)
        return None
    return s


def from_runs(root):
    root = Path(root).resolve()
    u = root / "u153"
    s = complete(u / "summary.json")
    if s:
        src = [f"source: {u}/summary.json (copied to docs/data/paper/runs/u153.json) and its stages' result.json "
               f"(not committed); drpack commit {s.get('drpack_commit', 'unknown')}", run_line(root, "u153")]
        u153_full(s, src)
        if "repeatability" in s:
            # The summary's porosity is the core's; Table 2's is the sphere's: read it from each loose stage.
            rows = []
            for r in s["repeatability"]["runs"]:
                d = u / ("loose" if r["seed"] == s["repeatability"]["runs"][0]["seed"] else f"loose_seed_{r['seed']}")
                ms = json.loads((d / "result.json").read_text())["analysis"]["measurement_sphere"]
                rows.append((r["seed"], ms["porosity"], ms["cn"], ms["dry_density_g_cm3"], r["particles"],
                             r["wall_seconds"]))
            write("u153_repeat.dat", ["Table 2: the loose state with seeds 1, 2, 3, in the 4.5 d_max sphere "
                                      "at (50, 50, 42.5) mm", *src],
                  columns(["seed", "sphere_porosity", "sphere_cn", "dry_density_g_cm3", "particles", "wall_s"], rows))
        loose = [json.loads((u / d / "result.json").read_text())["analysis"]
                 for d in ("loose", "loose_seed_2", "loose_seed_3") if (u / d / "result.json").exists()]
        if len(loose) == 3:
            rev = [[(r["diameter_dmax"], r["porosity"], r["cn"], r["particles"]) for r in a["rev"]] for a in loose]
            rows = [(d, n, cn, k, r2[1], r3[1]) for (d, n, cn, k), r2, r3 in zip(*rev)]
            write("u153_rev.dat", ["Figs. 4 and 5: the loose state's porosity and CN in spheres at (50, 50, 42.5) mm",
                                   *src], columns(["diameter_dmax", "seed1_porosity", "seed1_cn", "seed1_centres",
                                                   "seed2_porosity", "seed3_porosity"], rows))
            hs = [a["measurement_sphere"]["cn_histogram"] for a in loose]
            width = max(len(h) for h in hs)
            rows = [(k, *(h[k] if k < len(h) else 0 for h in hs)) for k in range(width)]
            write("u153_cn_histogram.dat", ["Fig. 6: the loose state's CN histogram in the 4.5 d_max sphere", *src],
                  columns(["cn", "seed1", "seed2", "seed3"], rows))
            rows = [(k + 1, a["cn_vs_size"]["a"], a["cn_vs_size"]["b"], a["cn_vs_size"]["r2"]) for k, a in enumerate(loose)]
            write("u153_cn_size_fits.dat", ["Fig. 7: CN = A exp(B d/d_min) in the loose state, per seed", *src],
                  columns(["seed", "A", "B", "r2"], rows))
            bins = [(b["d_ratio_mid"], b["mean_cn"], b["particles"], int(b["used_in_fit"]))
                    for b in loose[0]["cn_vs_size"]["bins"]]
            write("u153_cn_size_loose.dat", ["Fig. 7: CN against d/d_min in the loose state, seed 1, its size classes",
                                             *src], columns(["d_ratio_mid", "mean_cn", "particles", "used_in_fit"], bins))
        # Figs. 12 and 13: the CN histogram of each sweep state, and CN against size at mu_c = 0.
        hist = {}
        for r in s["sweep"]:
            f = u / "compact" / MU_FMT.format(r["mu_c"]) / "result.json"
            if f.exists():
                hist[r["mu_c"]] = json.loads(f.read_text())["analysis"]["measurement_sphere"]["cn_histogram"]
        if hist:
            mus = sorted(hist)
            width = max(len(h) for h in hist.values())
            rows = [(k, *(hist[m][k] if k < len(hist[m]) else 0 for m in mus)) for k in range(width)]
            write("u153_sweep_cn_histogram.dat", ["Fig. 12: the CN histogram in the 4.5 d_max sphere at each mu_c", *src],
                  columns(["cn", *(f"mu_{m:g}" for m in mus)], rows))
        f = u / "compact" / MU_FMT.format(0.0) / "result.json"
        if f.exists():
            a = json.loads(f.read_text())["analysis"]["cn_vs_size"]
            bins = [(b["d_ratio_mid"], b["mean_cn"], b["particles"], int(b["used_in_fit"])) for b in a["bins"]]
            write("u153_cn_size_dense.dat", [f"Fig. 13: CN against d/d_min at mu_c = 0: CN = {a['a']:.6g} "
                                             f"exp({a['b']:.6g} d/d_min), R2 {a['r2']:.6g}", *src],
                  columns(["d_ratio_mid", "mean_cn", "particles", "used_in_fit"], bins))
    for g in ("U153", "A", "B", "C"):
        f = root / "gradings-reduced" / g / "summary.json"
        s = complete(f)
        if s:
            gradings_summary(s, f"gradings_reduced_{g}", [f"source: {f} (copied to docs/data/paper/runs/"
                                                          f"gradings-reduced_{g}.json; drpack commit "
                                                          f"{s.get('drpack_commit', 'unknown')})",
                                                          run_line(root, "gradings-reduced")], f"grading {g}, reduced box")
    for g in ("A", "B", "C"):
        f = root / "full" / g / "summary.json"
        s = complete(f)
        if s:
            gradings_summary(s, f"gradings_full_{g}", [f"source: {f} (copied to docs/data/paper/runs/full-{g}.json; "
                                                       f"drpack commit "
                                                       f"{s.get('drpack_commit', 'unknown')})",
                                                       run_line(root, f"full-{g}")], f"grading {g}, full box 10 x 10 x 30 cm")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--runs", metavar="ROOT", help="the output root of scripts/paper/run.sh")
    args = p.parse_args()
    committed()
    if args.runs:
        from_runs(args.runs)
    print(f"collect.py: {OUT}")


if __name__ == "__main__":
    main()
