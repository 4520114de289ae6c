"""Shared fixtures of the Python module's tests: the module, the CLI of the same build and the
tiny case. Run with the build's python/ folder on PYTHONPATH (scripts/test.sh does):
    PYTHONPATH=build-py/python python3 -m pytest tests/python
"""
import os
import pathlib
import subprocess
import sys
import textwrap
import time

import pytest

import drpack

DATA = pathlib.Path(__file__).parent / "data"


@pytest.fixture(scope="session")
def cli():
    """The drpack CLI built beside the module (<build>/python/drpack*.so, <build>/drpack)."""
    path = pathlib.Path(drpack.__file__).resolve().parent.parent / "drpack"
    if not path.exists():
        pytest.skip(f"no CLI at {path}: build the drpack target too")
    return str(path)


@pytest.fixture(scope="session")
def tiny_toml():
    return DATA / "tiny.toml"


@pytest.fixture(scope="session")
def tiny_case(tiny_toml):
    return drpack.Case.from_toml(str(tiny_toml))


# In a child process: drpack's stop request lasts for the life of the process.
INTERRUPTED_RUN = textwrap.dedent("""
    import os, signal, sys, threading
    import drpack
    case = drpack.Case.from_toml(sys.argv[1])
    signal.signal(signal.SIGINT, signal.default_int_handler)  # even if started with Ctrl-C ignored
    threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT)).start()  # Ctrl-C after 1 s
    with drpack.Pipeline(case, sys.argv[2]) as pipeline:
        try:
            pipeline.loose()
        except KeyboardInterrupt as stop:
            print(stop, file=sys.stderr)
            sys.exit(130)
    sys.exit(0)
""")


@pytest.fixture(scope="session")
def tiny_runs(tiny_case, tiny_toml, tmp_path_factory):
    """The tiny case's loose stage interrupted by Ctrl-C, then run twice: what each call gave.
    One deposition for all the tests that need a state (test_run, test_specimen)."""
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
