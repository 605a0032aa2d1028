"""pytest setup: the tests import the built package (PYTHONPATH=<build>/python)."""

import os
import sys

import pytest

# python/ holds the source package without the compiled _sinav; never import it from there.
_python_dir = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path = [p for p in sys.path if os.path.abspath(p or os.curdir) != _python_dir]

try:
    import sinav  # noqa: F401
except ImportError as e:  # a clear failure, not a skip: the tests need the module
    raise ImportError(
        f"cannot import the sinav module ({e}); build it and run with PYTHONPATH=<build>/python, "
        "e.g. PYTHONPATH=build/python /usr/bin/python3 -m pytest -q python/tests") from e

REPO = os.path.dirname(_python_dir)


@pytest.fixture
def repo_dir():
    return REPO
