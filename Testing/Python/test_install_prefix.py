# SPDX-License-Identifier: BSD-3-Clause
"""``cmake --install`` gives a complete, relocatable product (docs/install.md).

The build (``VTKDEC_BUILD_DIR``) is installed into a temporary prefix, which is
then moved (renamed): what is checked runs from a tree that was made elsewhere.
Every child process runs with PYTHONPATH, PV_PLUGIN_PATH and LD_LIBRARY_PATH
removed from its environment, in a folder of its own, with only the prefix's
Python folder on PYTHONPATH where it needs one; the checks read
``/proc/self/maps`` to see that every vtkDEC library the process mapped came
from the prefix, never from the build tree.

- the layout: the library, the plugin and its plugins XML, the whole Python
  package (the same files as the build tree's), headers, the CMake package;
  every installed binary's RUNPATH is relative ($ORIGIN), no text file names the
  build tree or the place of the install;
- /usr/bin/python3 imports vtkdec from the prefix and runs a pipeline: the angle
  defect of an icosphere point by point against 2 pi minus the corner angles
  computed here, their sum 4 pi, the Euler characteristic against V - E + F,
  ``d1 @ d0 == 0``;
- pvpython imports vtkdec from the prefix, loads the installed plugin by its path
  and runs DEC Angle Defect and DEC Topology;
- a C++ project outside the tree (Testing/Install/consumer) finds vtkDEC in the
  prefix with find_package, builds, links DEC::Filters and runs.
"""

import json
import os
import shutil
import subprocess
import textwrap

import pytest

import dectest

SCRUBBED = ("PYTHONPATH", "PV_PLUGIN_PATH", "LD_LIBRARY_PATH", "PV_PLUGIN_CONFIG_FILE",
            "VTKDEC_PLUGIN")
MULTIARCH = "x86_64-linux-gnu"
LIBDIR = os.path.join("lib", MULTIARCH)
PYTHONDIR = os.path.join("lib", "python3", "dist-packages")
PLUGINDIR = os.path.join(LIBDIR, "paraview-5.11", "plugins")


def clean_env(**extra):
    """The test's environment without the variables that point into the build tree."""
    env = {k: v for k, v in os.environ.items() if k not in SCRUBBED}
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    env.update(extra)
    return env


def run(command, cwd, env, timeout=300):
    proc = subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)
    assert proc.returncode == 0, "%s exited with %d:\n%s\n%s" % (
        " ".join(command), proc.returncode, proc.stdout[-4000:], proc.stderr[-4000:])
    return proc


def last_json(stdout):
    """The facts a child script printed as its last line."""
    return json.loads(stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    """The build installed into a temporary prefix, then moved to another folder."""
    build = dectest.BUILD_DIR
    dectest.require(os.path.isfile(os.path.join(build, "cmake_install.cmake")),
                    "no configured build at %s (set VTKDEC_BUILD_DIR)" % build)
    root = tmp_path_factory.mktemp("install")
    staged = root / "staged"
    run(["cmake", "--install", build, "--prefix", str(staged)], cwd=str(root), env=clean_env())
    moved = root / "prefix"
    staged.rename(moved)
    return str(moved)


# The lines a child Python prints: the vtkDEC libraries it mapped, as JSON.
MAPS = '''
import json
def dec_maps():
    with open("/proc/self/maps") as f:
        return sorted({l.split()[-1] for l in f if "DEC" in l.split()[-1].rsplit("/", 1)[-1]})
'''


def test_layout(prefix):
    expected = [
        os.path.join(LIBDIR, "libDECCore.so"),
        os.path.join(LIBDIR, "libDECIO.so"),
        os.path.join(LIBDIR, "libDECFilters.so"),
        os.path.join(PLUGINDIR, "DECPlugin", "DECPlugin.so"),
        os.path.join(PLUGINDIR, "vtkdec.plugins.xml"),
        os.path.join("include", "vtkDEC", "vtkDECComplex.h"),
        os.path.join("include", "vtkDEC", "vtkDECAngleDefect.h"),
        os.path.join("include", "vtkDEC", "DECFiltersModule.h"),
        os.path.join(LIBDIR, "cmake", "vtkDEC", "vtkDECConfig.cmake"),
        os.path.join(LIBDIR, "cmake", "vtkDEC", "vtkDECConfigVersion.cmake"),
        os.path.join(LIBDIR, "cmake", "vtkDEC", "vtkDEC-targets.cmake"),
    ]
    missing = [p for p in expected if not os.path.isfile(os.path.join(prefix, p))]
    assert not missing, "not installed: %s" % missing

    # The whole Python package: every file of the build tree's, the pure-Python layer too.
    package = os.path.join(prefix, PYTHONDIR, "vtkdec")
    built = os.path.join(dectest.BUILD_DIR, "python", "vtkdec")
    installed = sorted(f for f in os.listdir(package) if f != "__pycache__")
    assert installed == sorted(f for f in os.listdir(built) if f != "__pycache__")
    for name in ("__init__.py", "_forms.py", "meshes.py", "DECFilters.so"):
        assert name in installed
    for name in installed:
        if name.endswith(".py"):
            with open(os.path.join(package, name)) as a, \
                    open(os.path.join(dectest.SOURCE_DIR, "Python", "vtkdec", name)) as b:
                assert a.read() == b.read(), "%s differs from Python/vtkdec/%s" % (name, name)

    # Plugins XML: listed, not loaded at start.
    with open(os.path.join(prefix, PLUGINDIR, "vtkdec.plugins.xml")) as f:
        xml = f.read()
    assert '<Plugin name="DECPlugin" auto_load="0"/>' in xml, xml
    # paraview.conf belongs to the Debian package only (test_debian_package.py).
    assert not os.path.exists(os.path.join(prefix, "bin", "paraview.conf"))

    # Relocatable: relative RUNPATHs; no text file names the build tree or the first prefix.
    binaries, texts = [], []
    for folder, _, files in os.walk(prefix):
        for name in files:
            path = os.path.join(folder, name)
            with open(path, "rb") as f:
                (binaries if f.read(4) == b"\x7fELF" else texts).append(path)
    assert len(binaries) >= 7, binaries
    for path in binaries:
        dynamic = subprocess.run(["readelf", "-d", path], capture_output=True, text=True).stdout
        for line in dynamic.splitlines():
            if "RUNPATH" in line or "RPATH" in line:
                entries = line.split("[", 1)[1].rstrip("]").split(":")
                bad = [e for e in entries if e and not e.startswith("$ORIGIN")]
                assert not bad, "%s: RUNPATH %s is not relative" % (path, bad)
    for path in texts:
        with open(path, errors="replace") as f:
            text = f.read()
        for forbidden in (os.path.realpath(dectest.BUILD_DIR), os.path.dirname(prefix)):
            assert forbidden not in text, "%s names %s" % (path, forbidden)


def test_python_imports_from_prefix(prefix, tmp_path):
    script = MAPS + textwrap.dedent('''
        import math
        import numpy as np
        import vtkdec
        from vtkdec import meshes
        from vtkmodules.util.numpy_support import vtk_to_numpy

        pd = meshes.icosphere(3)
        points = vtk_to_numpy(pd.GetPoints().GetData())
        triangles = meshes.to_arrays(pd)[1]
        f = vtkdec.vtkDECAngleDefect()
        f.SetInputData(pd)
        f.Update()
        out = f.GetOutput()
        defect = vtk_to_numpy(out.GetPointData().GetArray("AngleDefect"))
        # The same, from the corner angles.
        angles = np.zeros(len(points))
        for k in range(3):
            a, b, c = triangles[:, k], triangles[:, (k + 1) % 3], triangles[:, (k + 2) % 3]
            u, v = points[b] - points[a], points[c] - points[a]
            cos = np.einsum("ij,ij->i", u, v) / np.linalg.norm(u, axis=1) / np.linalg.norm(v, axis=1)
            np.add.at(angles, a, np.arccos(np.clip(cos, -1, 1)))
        edges = np.unique(np.sort(np.concatenate(
            [triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1), axis=0)
        ops = vtkdec.operators(pd)
        print(json.dumps({
            "file": vtkdec.__file__, "filters_file": vtkdec.DECFilters.__file__,
            "operators": callable(vtkdec.operators), "maps": dec_maps(),
            "worst": float(np.abs(defect - (2 * math.pi - angles)).max()),
            "total_over_pi": float(defect.sum() / math.pi),
            "euler": float(out.GetFieldData().GetArray("EulerCharacteristic").GetTuple1(0)),
            "v_e_f": int(len(points) - len(edges) + len(triangles)),
            "d1d0": int((ops.d1 @ ops.d0).count_nonzero()),
            "d0_shape": list(ops.d0.shape), "edges": int(len(edges)),
        }))
    ''')
    path = tmp_path / "prefix_python.py"
    path.write_text(script)
    env = clean_env(PYTHONPATH=os.path.join(prefix, PYTHONDIR))
    facts = last_json(run(["/usr/bin/python3", str(path)], cwd=str(tmp_path), env=env).stdout)
    package = os.path.join(prefix, PYTHONDIR, "vtkdec")
    assert facts["file"] == os.path.join(package, "__init__.py")
    assert facts["filters_file"] == os.path.join(package, "DECFilters.so")
    assert facts["operators"]
    assert facts["maps"], "no vtkDEC library mapped"
    assert all(m.startswith(prefix + os.sep) for m in facts["maps"]), facts["maps"]
    assert os.path.join(prefix, LIBDIR, "libDECFilters.so") in facts["maps"]
    assert facts["worst"] < 1e-12
    assert abs(facts["total_over_pi"] - 4.0) < 1e-12
    assert facts["euler"] == 2 and facts["v_e_f"] == 2
    assert facts["d1d0"] == 0 and facts["d0_shape"][0] == facts["edges"]


def test_pvpython_imports_and_loads_plugin_from_prefix(prefix, tmp_path):
    pvpython = dectest.require_pvpython()
    plugin = os.path.join(prefix, PLUGINDIR, "DECPlugin", "DECPlugin.so")
    script = MAPS + textwrap.dedent('''
        import math, sys
        import vtkdec
        from paraview.simple import *
        from paraview import servermanager
        from vtkmodules.util.numpy_support import vtk_to_numpy

        LoadPlugin(sys.argv[1], remote=False, ns=globals())
        mesh = Triangulate(Input=Sphere(ThetaResolution=20, PhiResolution=11))
        defect = servermanager.Fetch(DECAngleDefect(Input=mesh))
        topology = servermanager.Fetch(DECTopology(Input=mesh))
        print(json.dumps({
            "file": vtkdec.__file__, "maps": dec_maps(),
            "total_over_pi": float(vtk_to_numpy(
                defect.GetPointData().GetArray("AngleDefect")).sum() / math.pi),
            "euler": float(topology.GetFieldData().GetArray("EulerCharacteristic").GetTuple1(0)),
        }))
    ''')
    path = tmp_path / "prefix_pvpython.py"
    path.write_text(script)
    env = clean_env(PYTHONPATH=os.path.join(prefix, PYTHONDIR))
    proc = run([pvpython, "--dr", "--force-offscreen-rendering", str(path), plugin],
               cwd=str(tmp_path), env=env)
    facts = last_json(proc.stdout)
    assert facts["file"] == os.path.join(prefix, PYTHONDIR, "vtkdec", "__init__.py")
    assert plugin in facts["maps"], facts["maps"]
    assert all(m.startswith(prefix + os.sep) for m in facts["maps"]), facts["maps"]
    assert abs(facts["total_over_pi"] - 4.0) < 1e-9
    assert facts["euler"] == 2


def test_cxx_consumer_builds_against_prefix(prefix, tmp_path):
    ninja = shutil.which("ninja")
    dectest.require(ninja is not None, "ninja not found on PATH")
    source = os.path.join(dectest.SOURCE_DIR, "Testing", "Install", "consumer")
    build = tmp_path / "consumer"
    env = clean_env()
    # The package registry off: the prefix is the only place vtkDEC can come from.
    run(["cmake", "-S", source, "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
         "-DCMAKE_PREFIX_PATH=" + prefix, "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF"],
        cwd=str(tmp_path), env=env)
    with open(build / "CMakeCache.txt") as f:
        cache = f.read()
    assert "vtkDEC_DIR:PATH=%s" % os.path.join(prefix, LIBDIR, "cmake", "vtkDEC") in cache
    run(["ninja", "-C", str(build)], cwd=str(tmp_path), env=env)
    consumer = str(build / "consumer")
    linked = run(["ldd", consumer], cwd=str(tmp_path), env=env).stdout
    resolved = {line.split()[0]: line.split()[2] for line in linked.splitlines()
                if "libDEC" in line and "=>" in line}
    assert set(resolved) >= {"libDECFilters.so", "libDECCore.so"}, linked
    assert all(p.startswith(prefix + os.sep) for p in resolved.values()), resolved
    out = run([consumer], cwd=str(tmp_path), env=env).stdout
    print(out)
    assert "EulerCharacteristic 2 (mesh: 2)" in out
    assert "consumer: OK" in out
