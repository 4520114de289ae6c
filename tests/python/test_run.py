"""A stage run from Python: progress to a callback, Ctrl-C stopping it at a checkpoint, the rerun
resuming from that checkpoint and the next one reusing the finished stage."""
import os
import pathlib
import re
import subprocess
import sys
import textwrap
import time

import pytest

import drpack

# In a child process: drpack's stop request lasts for the life of the process.
INTERRUPTED_RUN = textwrap.dedent("""
    import os, signal, sys, threading
    import drpack
    case = drpack.Case.from_toml(sys.argv[1])
    threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT)).start()  # Ctrl-C after 1 s
    with drpack.Pipeline(case, sys.argv[2]) as pipeline:
        try:
            pipeline.loose()
        except KeyboardInterrupt as stop:
            print(stop, file=sys.stderr)
            sys.exit(130)
    sys.exit(0)
""")


@pytest.fixture(scope="module")
def runs(tiny_case, tiny_toml, tmp_path_factory):
    """Interrupts the loose stage, then runs it twice: (resumed, reused, progress, timings)."""
    out = tmp_path_factory.mktemp("tiny")
    child = subprocess.run([sys.executable, "-c", INTERRUPTED_RUN, str(tiny_toml), str(out)],
                           env=os.environ, capture_output=True, text=True, timeout=60)
    checkpoint = (out / "loose" / "checkpoint.drpk").exists()
    progress = []
    with drpack.Pipeline(tiny_case, str(out), progress=progress.append) as pipeline:
        start = time.monotonic()
        resumed = pipeline.loose()
        first = time.monotonic() - start
    with drpack.Pipeline(tiny_case, str(out)) as pipeline:
        start = time.monotonic()
        reused = pipeline.loose()
        second = time.monotonic() - start
    return {"child": child, "checkpoint": checkpoint, "resumed": resumed, "reused": reused,
            "progress": progress, "first": first, "second": second}


def test_ctrl_c_stops_at_a_checkpoint(runs):
    assert runs["child"].returncode == 130, runs["child"].stderr
    assert "stopped at t =" in runs["child"].stderr and "checkpoint is written" in runs["child"].stderr
    assert runs["checkpoint"]


def test_rerun_resumes_and_finishes(runs):
    resumed = runs["resumed"]
    assert resumed.converged
    assert 0.3 < resumed.porosity < 0.6
    assert pathlib.Path(resumed.dir, "state.drpk").exists()
    assert not pathlib.Path(resumed.dir, "checkpoint.drpk").exists()
    # The first progress report comes from where the interrupted run stopped, not from t = 0.
    stopped_at = float(re.search(r"stopped at t = ([0-9.]+) s", runs["child"].stderr).group(1))
    assert runs["progress"] and runs["progress"][0].time > stopped_at > 0.0
    assert all(p.stage.startswith("deposit") for p in runs["progress"])


def test_second_call_reuses_the_stage(runs):
    resumed, reused = runs["resumed"], runs["reused"]
    assert reused.hash == resumed.hash
    assert reused.porosity == resumed.porosity
    assert reused.porosity_standard_error == resumed.porosity_standard_error
    assert reused.result == resumed.result
    assert (reused.positions == resumed.positions).all()
    assert runs["second"] < 0.2 * runs["first"]


def test_output_folder_is_locked_while_a_pipeline_is_open(tiny_case, tmp_path):
    with drpack.Pipeline(tiny_case, str(tmp_path)):
        with pytest.raises(drpack.InputError) as caught:
            drpack.Pipeline(tiny_case, str(tmp_path))
        assert caught.value.field == "-o"
    drpack.Pipeline(tiny_case, str(tmp_path)).close()  # free again


def test_a_callback_error_ends_the_run(tiny_case, tmp_path):
    def fail(progress):
        raise RuntimeError("from the callback")

    with drpack.Pipeline(tiny_case, str(tmp_path), progress=fail) as pipeline:
        with pytest.raises(RuntimeError, match="from the callback"):
            pipeline.loose()
