"""A stage run from Python (conftest.tiny_runs): progress to a callback, Ctrl-C stopping it at a
checkpoint, the rerun resuming from that checkpoint and the next one reusing the finished stage."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

import drpack


def test_ctrl_c_stops_at_a_checkpoint(tiny_runs):
    assert tiny_runs["child"].returncode == 130, tiny_runs["child"].stderr
    assert "stopped at t =" in tiny_runs["child"].stderr and "checkpoint is written" in tiny_runs["child"].stderr
    assert tiny_runs["checkpoint"]


def test_rerun_resumes_and_finishes(tiny_runs):
    resumed = tiny_runs["resumed"]
    assert resumed.converged
    assert 0.3 < resumed.porosity < 0.6
    assert pathlib.Path(resumed.dir, "state.drpk").exists()
    assert not pathlib.Path(resumed.dir, "checkpoint.drpk").exists()
    # The first progress report comes from where the interrupted run stopped, not from t = 0.
    stopped_at = float(re.search(r"stopped at t = ([0-9.]+) s", tiny_runs["child"].stderr).group(1))
    assert tiny_runs["progress"] and tiny_runs["progress"][0].time > stopped_at > 0.0
    assert all(p.stage.startswith("deposit") for p in tiny_runs["progress"])


def test_second_call_reuses_the_stage(tiny_runs):
    resumed, reused = tiny_runs["resumed"], tiny_runs["reused"]
    assert reused.hash == resumed.hash
    assert reused.porosity == resumed.porosity
    assert reused.porosity_standard_error == resumed.porosity_standard_error
    assert reused.result == resumed.result
    assert (reused.positions == resumed.positions).all()
    assert tiny_runs["second"] < 0.2 * tiny_runs["first"]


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


# Ctrl-C, then the same process runs the stage again: the stop request must not outlive its run.
RUN_AGAIN = """
import os, signal, sys, threading
import drpack
case = drpack.Case.from_toml(sys.argv[1])
signal.signal(signal.SIGINT, signal.default_int_handler)  # even if started with Ctrl-C ignored
threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT)).start()
with drpack.Pipeline(case, sys.argv[2]) as pipeline:
    try:
        pipeline.loose()
        sys.exit(3)  # the Ctrl-C came too late to test anything
    except KeyboardInterrupt:
        pass
    print("converged" if pipeline.loose().converged else "not converged")
"""


def test_a_process_runs_again_after_ctrl_c(tiny_toml, tmp_path):
    child = subprocess.run([sys.executable, "-c", RUN_AGAIN, str(tiny_toml), str(tmp_path)],
                           env=os.environ, capture_output=True, text=True, timeout=60)
    assert child.returncode == 0, child.stderr
    assert child.stdout.strip().splitlines()[-1] == "converged"  # after the log lines
