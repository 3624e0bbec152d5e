"""pytest configuration for the vtkDEC Python tests.

CTest runs each ``test_*.py`` with PYTHONPATH=<build>/python and the
VTKDEC_* variables set (see Testing/CMakeLists.txt). When pytest is run by
hand, ``<repo>/build/python`` (or ``$VTKDEC_BUILD_DIR/python``) is put on
``sys.path`` so that ``import vtkdec`` finds the compiled module. Always use
``/usr/bin/python3 -m pytest`` (Debian's interpreter sees ParaView's VTK).
"""

import os
import sys

import pytest

_HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.environ.get("VTKDEC_SOURCE_DIR") or os.path.dirname(os.path.dirname(_HERE))
BUILD_DIR = os.environ.get("VTKDEC_BUILD_DIR") or os.path.join(SOURCE_DIR, "build")
SHARED_MESHES = os.environ.get("VTKDEC_SHARED_MESHES") or os.path.join(
    SOURCE_DIR, os.pardir, "shared", "data", "meshes")
PLUGIN = os.environ.get("VTKDEC_PLUGIN") or os.path.join(
    BUILD_DIR, "lib", "paraview-plugins", "DECPlugin", "DECPlugin.so")

_python_dir = os.path.join(BUILD_DIR, "python")
if os.path.isdir(_python_dir) and _python_dir not in sys.path:
    sys.path.insert(0, _python_dir)
if _HERE not in sys.path:
    sys.path.insert(0, _HERE)  # for "import dectest"

import dectest  # noqa: E402


@pytest.fixture(scope="session")
def meshes():
    """The ``vtkdec.meshes`` generator module."""
    from vtkdec import meshes as module
    return module


@pytest.fixture(scope="session")
def source_dir():
    """The repository root."""
    return SOURCE_DIR


@pytest.fixture(scope="session")
def build_dir():
    """The CMake build directory the tests run against."""
    return BUILD_DIR


@pytest.fixture(scope="session")
def shared_meshes_dir():
    """The folder of third-party meshes; skips the test when it is absent."""
    path = os.path.abspath(SHARED_MESHES)
    if not os.path.isdir(path):
        pytest.skip("shared meshes folder not found: %s" % path)
    return path


@pytest.fixture(scope="session")
def plugin_path():
    """The built ParaView plugin; skips the test when it is absent."""
    if not os.path.isfile(PLUGIN):
        pytest.skip("ParaView plugin not built: %s" % PLUGIN)
    return PLUGIN


@pytest.fixture
def run_filter():
    """``dectest.run_filter``: update a filter, return (output, errors, warnings)."""
    return dectest.run_filter
