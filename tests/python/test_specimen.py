"""Specimens as arrays, bit for bit as the exports write them, and the analysis of arrays equal to
`drpack analyze` of the same file."""
import json
import subprocess

import numpy as np
import pytest

import drpack


@pytest.fixture(scope="module")
def state(tiny_runs):
    """A finished loose state (conftest.tiny_runs)."""
    return tiny_runs["reused"]


@pytest.fixture(scope="module")
def exported(state, cli, tmp_path_factory):
    folder = tmp_path_factory.mktemp("exports")
    paths = {}
    for fmt, ext in [("csv", "csv"), ("lammps", "data")]:
        paths[fmt] = str(folder / f"loose.{ext}")
        subprocess.run([cli, "export", f"{state.dir}/state.drpk", "--format", fmt, "-o", paths[fmt]],
                       check=True, capture_output=True)
    return paths


def test_arrays_are_read_only_views(state):
    positions = state.positions
    assert positions.shape == (len(state.radii), 3) and positions.dtype == np.float64
    assert not positions.flags.owndata and not positions.flags.writeable
    assert np.shares_memory(positions, state.positions)  # no copy per access
    with pytest.raises(ValueError):
        positions[0, 0] = 0.0


def test_arrays_match_the_csv_export_bit_for_bit(state, exported):
    # comment lines (units, density, what cn counts), the column names, then x,y,z,r,cn in 17 digits
    lines = [line for line in open(exported["csv"]) if not line.startswith("#")]
    assert lines[0].strip() == "x,y,z,r,cn"
    table = np.loadtxt(lines[1:], delimiter=",")
    from_state = drpack.read_specimen(f"{state.dir}/state.drpk")
    from_csv = drpack.read_specimen(exported["csv"])
    for s in (from_state, from_csv, state):
        assert np.array_equal(s.positions, table[:, :3])
        assert np.array_equal(s.radii, table[:, 3])
    assert from_state.cn is None  # a state file stores no contact counts
    assert np.array_equal(from_csv.cn, table[:, 4].astype(int))
    gap = 0.02 * 2.0 * from_state.radii.min()  # the export's tolerance
    assert np.array_equal(drpack.contact_counts(from_state.positions, from_state.radii, gap), from_csv.cn)


def cli_analysis(cli, path, case_file):
    out = subprocess.run([cli, "analyze", path, "--case", case_file], check=True, capture_output=True, text=True)
    return json.loads(out.stdout[out.stdout.index("{"):])  # after any log lines


def test_analysis_of_arrays_equals_the_cli(state, cli, tiny_case, tiny_toml):
    path = f"{state.dir}/state.drpk"
    expected = cli_analysis(cli, path, str(tiny_toml))
    specimen = drpack.read_specimen(path)
    assert specimen.shape == "box"
    from_arrays = drpack.analyze(specimen.positions, specimen.radii, box=specimen.box,
                                 platen=specimen.platen, settings=tiny_case.analysis)
    assert from_arrays.to_dict() == expected
    assert specimen.analyze(tiny_case.analysis).to_dict() == expected
    assert from_arrays.core_porosity == expected["core"]["porosity"]
    assert from_arrays.core_porosity_standard_error == expected["core"]["standard_error"]
    assert from_arrays.sphere_porosity == expected["measurement_sphere"]["porosity"]
    assert from_arrays.cn_vs_size == expected["cn_vs_size"]
    assert np.array_equal(from_arrays.height_profile[:, 2],
                          [row["porosity"] for row in expected["profile_height"]])


def test_another_codes_file_is_measured_as_the_cli_does(exported, cli, tiny_case, tiny_toml):
    specimen = drpack.read_specimen(exported["lammps"])  # a LAMMPS data file, as from another code
    expected = cli_analysis(cli, exported["lammps"], str(tiny_toml))
    assert specimen.analyze(tiny_case.analysis).to_dict() == expected


def test_bad_arrays_name_what_is_wrong():
    positions = np.full((4, 3), 0.01)
    with pytest.raises(drpack.InputError) as caught:
        drpack.analyze(positions, np.full(3, 0.001), box=(0.02, 0.02, 0.02))
    assert caught.value.field == "radii"
    with pytest.raises(drpack.InputError) as caught:
        drpack.analyze(positions, np.full(4, 0.001), box=(0.02, -0.02, 0.02))
    assert caught.value.field == "box"
    with pytest.raises(drpack.InputError):
        drpack.analyze(positions, np.array([0.001, 0.001, -0.001, 0.001]), box=(0.02, 0.02, 0.02))


def test_a_periodic_lattice_is_measured_through_its_images():
    """A simple cubic lattice shifted against the faces of a periodic cell: the core sees the
    spheres across the faces, so it has the lattice's porosity exactly."""
    a, r, n = 2e-3, 0.9e-3, 5
    sites = [((i * a + 0.7e-3) % (n * a), (j * a + 0.5e-3) % (n * a), (k + 0.5) * a)
             for i in range(n) for j in range(n) for k in range(8)]
    positions, radii = np.array(sites), np.full(len(sites), r)
    settings = drpack.AnalysisSettings()
    settings.sphere_centre, settings.sphere_diameter_dmax = (5e-3, 5e-3, 8e-3), 2.0
    settings.core_margin_dmax, settings.block_dmax = a / (2 * r), 1.0  # a margin of one period
    box = (n * a, n * a, 8 * a)
    exact = 1.0 - 4.0 / 3.0 * np.pi * r**3 / a**3
    cell = drpack.analyze(positions, radii, box=box, platen=8 * a, settings=settings, shape="periodic")
    # The core is whole periods of the lattice: one lattice spacing above the floor and below the
    # platen, and the whole cell laterally.
    assert cell.core_porosity == pytest.approx(exact, abs=1e-12)
    with pytest.raises(drpack.InputError) as caught:
        drpack.analyze(positions, radii, box=box, shape="sphere")
    assert caught.value.field == "shape"
