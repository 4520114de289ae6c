"""Shared fixtures of the Python module's tests: the module, the CLI of the same build and the
tiny case. Run with the build's python/ folder on PYTHONPATH (scripts/test.sh does):
    PYTHONPATH=build-py/python python3 -m pytest tests/python
"""
import pathlib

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
