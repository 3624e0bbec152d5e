"""pytest configuration and the shared fixtures of the vtkDEC Python tests.

CTest runs each ``test_*.py`` with PYTHONPATH=<build>/python and the
VTKDEC_* variables set (see Testing/CMakeLists.txt). When pytest is run by
hand, ``<repo>/build/python`` (or ``$VTKDEC_BUILD_DIR/python``) is put on
``sys.path`` so that ``import vtkdec`` finds the compiled module. Always use
``/usr/bin/python3 -m pytest`` (Debian's interpreter sees ParaView's VTK).

Fixtures that need a prerequisite (``shared_meshes_dir``, ``plugin_path``,
``run_pvpython``) skip the test with a message when it is missing, and fail
it under CI (``CI=true``); see ``dectest.require``.
"""

import os
import subprocess
import sys

import pytest

_HERE = os.path.dirname(os.path.abspath(__file__))
if _HERE not in sys.path:
    sys.path.insert(0, _HERE)  # for "import dectest" and "import imagetest"

import dectest  # noqa: E402

_python_dir = os.path.join(dectest.BUILD_DIR, "python")
if os.path.isdir(_python_dir) and _python_dir not in sys.path:
    sys.path.insert(0, _python_dir)


@pytest.fixture(scope="session")
def meshes():
    """The ``vtkdec.meshes`` generator module."""
    from vtkdec import meshes as module
    return module


@pytest.fixture(scope="session")
def source_dir():
    """The repository root."""
    return dectest.SOURCE_DIR


@pytest.fixture(scope="session")
def build_dir():
    """The CMake build directory the tests run against."""
    return dectest.BUILD_DIR


@pytest.fixture(scope="session")
def shared_meshes_dir():
    """The folder of third-party meshes; skips the test when it is absent (fails under CI)."""
    return dectest.require_shared_meshes()


@pytest.fixture(scope="session")
def plugin_path():
    """The built ParaView plugin; skips the test when it is absent (fails under CI)."""
    return dectest.require_plugin()


@pytest.fixture
def run_pvpython(plugin_path, tmp_path):
    """Run a pvpython script: ``run_pvpython(text)`` writes ``text`` to a file and
    runs ``pvpython --dr --force-offscreen-rendering <file> <plugin>`` (so the
    script finds the plugin in ``sys.argv[1]``); returns the CompletedProcess
    (text output captured). Skips without pvpython or the plugin (fails under CI)."""
    pvpython = dectest.require_pvpython()

    def run(script_text, name="script_pv.py", timeout=300):
        script = tmp_path / name
        script.write_text(script_text)
        return subprocess.run([pvpython, "--dr", "--force-offscreen-rendering", str(script),
                               plugin_path], capture_output=True, text=True, timeout=timeout)
    return run


@pytest.fixture
def run_filter():
    """``dectest.run_filter``: update a filter, return (output, errors, warnings)."""
    return dectest.run_filter


# --- image tests ------------------------------------------------------------------

@pytest.fixture(scope="session")
def baseline_dir():
    """Testing/Data/Baseline, the folder of the image baselines."""
    return os.path.join(dectest.SOURCE_DIR, "Testing", "Data", "Baseline")


@pytest.fixture(scope="session")
def temp_dir():
    """<build>/Testing/Temporary, where a failing image test writes its images."""
    return os.path.join(dectest.BUILD_DIR, "Testing", "Temporary")
