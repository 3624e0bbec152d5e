# SPDX-License-Identifier: BSD-3-Clause
"""The Debian package puts the plugin and the Python package where Debian's
ParaView and Python find them (docs/install.md).

The package is made from the build (``cpack -G DEB`` in VTKDEC_BUILD_DIR, into a
temporary folder), installed with ``apt-get install ./vtkdec_<version>_amd64.deb``,
used with no PYTHONPATH, PV_PLUGIN_PATH or LD_LIBRARY_PATH, each program started
in a folder of its own, then removed with ``apt-get remove``:

- the file is vtkdec_<version>_amd64.deb; its Depends names the package of every
  library a binary of it links (each found here with readelf, ldd and dpkg -S),
  and python3-paraview, python3-numpy, python3-scipy; no postrm, ldconfig by trigger;
- installed: the plugin in /usr/lib/x86_64-linux-gnu/paraview-5.11/plugins, the
  Python package in /usr/lib/python3/dist-packages, the libraries in ldconfig's
  cache, /usr/bin/paraview.conf naming ParaView's plugins XML and vtkdec's;
- /usr/bin/python3 imports vtkdec and runs a pipeline (total angle defect 4 pi,
  Euler characteristic 2, ``d1 @ d0 == 0``), every vtkDEC library from /usr/lib;
- pvpython lists DECPlugin (and ParaView's own plugins) without loading it, loads
  it by name (LoadDistributedPlugin) and runs DEC Angle Defect; imports vtkdec;
- the paraview GUI (Xvfb) loads it by name (--plugins=DECPlugin) and a playback
  clicks Filters > DEC > DEC Angle Defect, Apply;
- ``apt-get remove`` leaves no file or folder of the package (nor Python's
  byte-code), dpkg no longer knows it, python3 no longer imports vtkdec.

The package is removed whatever happens (the fixture's finalizer), so a failing
check does not leave it installed. Installing needs root: elsewhere the test is
skipped, under CI (CI=true) it fails. CTest runs it alone (RUN_SERIAL): while it
is installed, ParaView lists a second DECPlugin and python3 finds a second vtkdec.
"""

import json
import os
import shutil
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ElementTree

import pytest

import dectest

sys.path.insert(0, os.path.join(dectest.SOURCE_DIR, "Testing", "ParaView"))
import guitest  # noqa: E402

PACKAGE = "vtkdec"
PLUGINS = "/usr/lib/x86_64-linux-gnu/paraview-5.11/plugins"
PLUGIN = PLUGINS + "/DECPlugin/DECPlugin.so"
PACKAGE_DIR = "/usr/lib/python3/dist-packages/vtkdec"
LIBRARY = "/usr/lib/x86_64-linux-gnu/libDECFilters.so"
CONF = "/usr/bin/paraview.conf"
SCRUBBED = ("PYTHONPATH", "PV_PLUGIN_PATH", "LD_LIBRARY_PATH", "PV_PLUGIN_CONFIG_FILE",
            "VTKDEC_PLUGIN", "PYTHONDONTWRITEBYTECODE")


def clean_env():
    """The test's environment without anything that points a program at the build tree.
    Python may write its byte-code (as a user's root would): removal must clean it."""
    env = {k: v for k, v in os.environ.items() if k not in SCRUBBED}
    env["DEBIAN_FRONTEND"] = "noninteractive"
    return env


def run(command, cwd, timeout=300, check=True):
    proc = subprocess.run(command, cwd=str(cwd), env=clean_env(), capture_output=True,
                          text=True, timeout=timeout)
    if check:
        assert proc.returncode == 0, "%s exited with %d:\n%s\n%s" % (
            " ".join(command), proc.returncode, proc.stdout[-4000:], proc.stderr[-4000:])
    return proc


def status():
    """dpkg's status of the package ('' when dpkg does not know it)."""
    proc = subprocess.run(["dpkg-query", "-W", "-f=${Status}", PACKAGE],
                          capture_output=True, text=True)
    known = proc.stdout.strip() if proc.returncode == 0 else ""
    return "" if known.endswith(" not-installed") else known


def apt(*args, cwd="/"):
    command = ["apt-get", "-y", "-o", "DPkg::Lock::Timeout=120"] + list(args)
    return subprocess.run(command, cwd=str(cwd), env=clean_env(), capture_output=True,
                          text=True, timeout=600)


def remove(how="remove"):
    proc = apt(how, PACKAGE)
    print("apt-get %s %s: %d\n%s%s" % (how, PACKAGE, proc.returncode, proc.stdout, proc.stderr))
    return proc


def last_json(stdout):
    return json.loads(stdout.strip().splitlines()[-1])


def ldconfig_has(name):
    return any(line.strip().startswith(name + " ") for line in
               subprocess.run(["ldconfig", "-p"], capture_output=True, text=True).stdout
               .splitlines())


@pytest.fixture(scope="module")
def package(tmp_path_factory):
    """The .deb made from the build: its path, control fields and the paths it holds."""
    build = dectest.BUILD_DIR
    config = os.path.join(build, "CPackConfig.cmake")
    dectest.require(os.path.isfile(config), "no CPackConfig.cmake in %s (set VTKDEC_BUILD_DIR)"
                    % build)
    for tool in ("cpack", "dpkg-deb", "dpkg-shlibdeps", "apt-get"):
        dectest.require(shutil.which(tool) is not None, "%s not found on PATH "
                        "(scripts/install-deps.sh installs it)" % tool)
    with open(config) as f:
        version = [line.split('"')[1] for line in f
                   if line.startswith("set(CPACK_PACKAGE_VERSION ")][0]
    out = tmp_path_factory.mktemp("deb")
    run(["cpack", "-G", "DEB", "--config", config, "-B", str(out)], cwd=build)
    debs = sorted(p.name for p in out.iterdir() if p.name.endswith(".deb"))
    assert debs == ["%s_%s_amd64.deb" % (PACKAGE, version)], debs
    deb = out / debs[0]
    fields = {}
    for key in ("Package", "Version", "Architecture", "Depends"):
        fields[key] = run(["dpkg-deb", "-f", str(deb), key], cwd=out).stdout.strip()
    listing = run(["dpkg-deb", "-c", str(deb)], cwd=out).stdout
    paths = [line.split(None, 5)[5].split(" -> ")[0] for line in listing.splitlines()]
    paths = [os.path.normpath(p.lstrip(".")) for p in paths]
    return {"deb": deb, "version": version, "fields": fields, "paths": paths, "dir": out}


@pytest.fixture(scope="module")
def installed(package):
    """The package installed with apt-get; removed at the end whatever happened."""
    dectest.require(os.geteuid() == 0, "installing the package needs root")
    if status():
        # Left by an interrupted run under CI; elsewhere it may be someone's own install.
        dectest.require(dectest.IN_CI, "%s is installed here (%s); the test would replace "
                        "and remove it" % (PACKAGE, status()))
        assert remove("purge").returncode == 0
    existed = {p for p in package["paths"] if os.path.lexists(p)}
    clashes = sorted(p for p in existed if not os.path.isdir(p))
    assert not clashes, "files of the package exist before installing it: %s" % clashes
    try:
        # As a user would: apt-get install ./vtkdec_<version>_amd64.deb in the folder of it.
        proc = apt("install", "--no-install-recommends", "./" + package["deb"].name,
                   cwd=package["dir"])
        assert proc.returncode == 0, "apt-get install failed:\n%s\n%s" % (proc.stdout,
                                                                         proc.stderr)
        assert status() == "install ok installed", status()
        files = [os.path.normpath(p) for p in subprocess.run(
            ["dpkg", "-L", PACKAGE], capture_output=True, text=True).stdout.splitlines()]
        yield {"files": files, "existed": existed}
    finally:
        if status():
            remove("purge")


def depends_names(depends):
    names = set()
    for clause in depends.split(","):
        for alternative in clause.split("|"):
            names.add(alternative.strip().split()[0].split(":")[0])
    return names


def test_package_file_and_depends(package, tmp_path):
    fields = package["fields"]
    assert fields["Package"] == PACKAGE
    assert fields["Version"] == package["version"]
    assert fields["Architecture"] == "amd64"
    # No postrm (dpkg would keep a removed package until purged); ldconfig by trigger.
    control = run(["dpkg-deb", "-I", str(package["deb"])], cwd=tmp_path).stdout
    members = set()
    for line in control.splitlines():  # "  384 bytes,  11 lines  *  postinst  #!/bin/sh"
        words = line.split()
        if len(words) > 4 and words[1] == "bytes," and words[3] == "lines":
            members.add(words[5] if words[4] == "*" else words[4])
    assert members == {"control", "md5sums", "postinst", "prerm", "triggers"}, members
    triggers = run(["dpkg-deb", "-I", str(package["deb"]), "triggers"], cwd=tmp_path).stdout
    assert triggers.split() == ["activate-noawait", "ldconfig"], triggers
    depends = depends_names(fields["Depends"])
    print("Depends:", fields["Depends"])
    for name in ("paraview", "python3-paraview", "python3", "python3-numpy", "python3-scipy"):
        assert name in depends, "Depends lacks %s: %s" % (name, fields["Depends"])

    # Every library a binary of the package links comes from a package Depends names.
    tree = tmp_path / "tree"
    run(["dpkg-deb", "-x", str(package["deb"]), str(tree)], cwd=tmp_path)
    owners, owner_of = {}, {}
    elves = []
    for folder, _, files in os.walk(tree):
        for name in files:
            path = os.path.join(folder, name)
            with open(path, "rb") as f:
                if f.read(4) == b"\x7fELF":
                    elves.append(path)
    assert len(elves) >= 7, elves
    for path in elves:
        dynamic = run(["readelf", "-d", path], cwd=tmp_path).stdout
        needed = [line.split("[", 1)[1].rstrip("]") for line in dynamic.splitlines()
                  if "(NEEDED)" in line]
        resolved = {}
        for line in run(["ldd", path], cwd=tmp_path).stdout.splitlines():
            parts = line.split()
            if len(parts) >= 3 and parts[1] == "=>":
                resolved[parts[0]] = parts[2]
            elif parts and parts[0].startswith("/"):  # the loader: "/lib64/ld-linux... (0x..)"
                resolved[os.path.basename(parts[0])] = parts[0]
        for lib in needed:
            where = resolved.get(lib)
            assert where and where != "not", "%s: %s not found" % (path, lib)
            if os.path.realpath(where).startswith(str(tree)):
                continue  # the package's own
            candidates = {where, os.path.realpath(where)}
            candidates |= {c[len("/usr"):] for c in list(candidates) if c.startswith("/usr/")}
            owner = None
            for candidate in sorted(candidates):
                if candidate not in owner_of:
                    proc = subprocess.run(["dpkg", "-S", candidate], capture_output=True,
                                          text=True)
                    owner_of[candidate] = (proc.stdout.split(":")[0].strip()
                                           if proc.returncode == 0 else None)
                owner = owner_of[candidate]
                if owner:
                    break
            assert owner, "%s: no package owns %s" % (path, where)
            owners.setdefault(owner, set()).add(lib)
    print("linked:", {k: sorted(v) for k, v in owners.items()})
    missing = {k: sorted(v) for k, v in owners.items() if k not in depends}
    assert not missing, "Depends lacks the packages of linked libraries: %s" % missing
    for name in ("libc6", "libstdc++6", "paraview"):
        assert name in owners, owners


def test_installed_where_paraview_and_python_look(installed):
    files = set(installed["files"])
    for path in (PLUGIN, PLUGINS + "/vtkdec.plugins.xml", PACKAGE_DIR + "/__init__.py",
                 PACKAGE_DIR + "/_forms.py", PACKAGE_DIR + "/meshes.py",
                 PACKAGE_DIR + "/DECFilters.so", LIBRARY, CONF,
                 "/usr/include/vtkDEC/vtkDECComplex.h",
                 "/usr/lib/x86_64-linux-gnu/cmake/vtkDEC/vtkDECConfig.cmake"):
        assert path in files and os.path.isfile(path), path
    assert ldconfig_has("libDECFilters.so"), "libDECFilters.so is not in ldconfig's cache"
    with open(CONF) as f:
        conf = f.read().split()
    assert conf == [PLUGINS + "/paraview.plugins.xml",
                    "../lib/x86_64-linux-gnu/paraview-5.11/plugins/vtkdec.plugins.xml"], conf
    root = ElementTree.parse(PLUGINS + "/vtkdec.plugins.xml").getroot()
    assert [(p.get("name"), p.get("auto_load")) for p in root] == [("DECPlugin", "0")]


# Prints, as JSON, what a child Python learnt; dec_maps(): the vtkDEC libraries mapped.
MAPS = '''
import json, os
def dec_maps():
    with open("/proc/self/maps") as f:
        return sorted({os.path.realpath(l.split()[-1]) for l in f
                       if "DEC" in l.split()[-1].rsplit("/", 1)[-1]})
'''


def test_python3_imports_vtkdec_without_environment(installed, tmp_path):
    script = MAPS + textwrap.dedent('''
        import math
        import vtkdec
        from vtkdec import meshes
        from vtkmodules.util.numpy_support import vtk_to_numpy
        pd = meshes.icosphere(3)
        f = vtkdec.vtkDECAngleDefect()
        f.SetInputData(pd)
        f.Update()
        out = f.GetOutput()
        ops = vtkdec.operators(pd)
        print(json.dumps({
            "file": vtkdec.__file__, "maps": dec_maps(),
            "total_over_pi": float(vtk_to_numpy(
                out.GetPointData().GetArray("AngleDefect")).sum() / math.pi),
            "euler": float(out.GetFieldData().GetArray("EulerCharacteristic").GetTuple1(0)),
            "v_e_f": pd.GetNumberOfPoints() - ops.d0.shape[0] + pd.GetNumberOfCells(),
            "d1d0": int((ops.d1 @ ops.d0).count_nonzero()),
        }))
    ''')
    (tmp_path / "deb_python.py").write_text(script)
    facts = last_json(run(["/usr/bin/python3", "deb_python.py"], cwd=tmp_path).stdout)
    assert facts["file"] == PACKAGE_DIR + "/__init__.py"
    assert LIBRARY in facts["maps"], facts["maps"]
    assert all(m.startswith("/usr/lib/") for m in facts["maps"]), facts["maps"]
    assert abs(facts["total_over_pi"] - 4.0) < 1e-12
    assert facts["euler"] == 2 and facts["v_e_f"] == 2
    assert facts["d1d0"] == 0


def test_pvpython_lists_and_loads_plugin_by_name(installed, tmp_path):
    pvpython = dectest.require_pvpython()
    script = MAPS + textwrap.dedent('''
        import math
        from paraview.simple import *
        from paraview import servermanager
        from vtkmodules.util.numpy_support import vtk_to_numpy

        def plugins():
            manager = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager()
            info = manager.GetLocalInformation()
            return {info.GetPluginName(i): {"file": os.path.realpath(info.GetPluginFileName(i)),
                                            "auto_load": bool(info.GetAutoLoad(i)),
                                            "loaded": bool(info.GetPluginLoaded(i))}
                    for i in range(info.GetNumberOfPlugins())}

        before = plugins()
        LoadDistributedPlugin("DECPlugin", remote=False, ns=globals())
        after = plugins()
        mesh = Triangulate(Input=Sphere(ThetaResolution=20, PhiResolution=11))
        defect = servermanager.Fetch(DECAngleDefect(Input=mesh))
        import vtkdec
        print(json.dumps({
            "before": before, "after": after.get("DECPlugin"), "maps": dec_maps(),
            "vtkdec": vtkdec.__file__,
            "total_over_pi": float(vtk_to_numpy(
                defect.GetPointData().GetArray("AngleDefect")).sum() / math.pi),
        }))
    ''')
    (tmp_path / "deb_pvpython.py").write_text(script)
    facts = last_json(run([pvpython, "--dr", "--force-offscreen-rendering", "deb_pvpython.py"],
                          cwd=tmp_path).stdout)
    listed = facts["before"].get("DECPlugin")
    assert listed == {"file": PLUGIN, "auto_load": False, "loaded": False}, facts["before"]
    # paraview.conf lists ParaView's own plugins too, none loaded.
    own = [p.get("name") for p in ElementTree.parse(PLUGINS + "/paraview.plugins.xml").getroot()]
    assert own and all(facts["before"].get(n, {}).get("loaded") is False for n in own), \
        sorted(facts["before"])
    assert facts["after"] == {"file": PLUGIN, "auto_load": False, "loaded": True}
    assert PLUGIN in facts["maps"] and LIBRARY in facts["maps"], facts["maps"]
    assert all(m.startswith("/usr/lib/") for m in facts["maps"]), facts["maps"]
    assert facts["vtkdec"] == PACKAGE_DIR + "/__init__.py"
    assert abs(facts["total_over_pi"] - 4.0) < 1e-9


GUI_SCRIPT = r'''
import json, math, os, traceback
from paraview.simple import *
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
out = {"errors": []}
try:
    info = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager() \
        .GetLocalInformation()
    for i in range(info.GetNumberOfPlugins()):
        if info.GetPluginName(i) == "DECPlugin":
            out["plugin"] = os.path.realpath(info.GetPluginFileName(i))
            out["loaded"] = bool(info.GetPluginLoaded(i))
    proxy = FindSource("DECAngleDefect1")
    out["input"] = proxy.Input.GetXMLName() if proxy is not None else None
    data = servermanager.Fetch(proxy)
    out["total_over_pi"] = float(vtk_to_numpy(
        data.GetPointData().GetArray("AngleDefect")).sum() / math.pi)
except Exception:
    out["errors"].append(traceback.format_exc())
with open(%(result)r, "w") as f:
    json.dump(out, f)
'''


def test_gui_loads_plugin_by_name(installed, tmp_path):
    paraview, xvfb = shutil.which("paraview"), shutil.which("xvfb-run")
    dectest.require(paraview is not None and xvfb is not None,
                    "paraview and xvfb-run are needed on PATH")
    result = tmp_path / "gui.json"
    script = tmp_path / "gui_check.py"
    script.write_text(GUI_SCRIPT % {"result": str(result)})
    events = tmp_path / "events.xml"
    events.write_text(guitest.playback([
        guitest.open_python_shell(),
        guitest.menu("menuSources", "Alphabetical", "SphereSource"), guitest.accept(),
        guitest.menu("menuFilters", "Alphabetical", "Triangulate"), guitest.accept(),
        guitest.menu("menuFilters", "DEC", "DECAngleDefect"), guitest.accept(),
        guitest.run_script(str(script))]))
    # -noreset: see Testing/CMakeLists.txt (a connection during a server reset fails).
    proc = run([xvfb, "-a", "-s", "-screen 0 1280x1024x24 -noreset", paraview, "--dr",
                "--plugins=DECPlugin", "--test-directory=" + str(tmp_path),
                "--test-script=" + str(events), "--exit"], cwd=tmp_path, timeout=240,
               check=False)
    assert proc.returncode == 0, "paraview exited with %d (a menu entry missing?):\n%s\n%s" % (
        proc.returncode, proc.stdout[-3000:], proc.stderr[-3000:])
    facts = json.loads(result.read_text())
    assert not facts["errors"], facts["errors"]
    assert facts.get("plugin") == PLUGIN and facts.get("loaded"), facts
    assert facts["input"] == "TriangleFilter"
    assert abs(facts["total_over_pi"] - 4.0) < 1e-9


def test_remove_leaves_nothing(installed, tmp_path):
    proc = remove()
    assert proc.returncode == 0, proc.stderr
    assert status() == "", "dpkg still knows %s: %s" % (PACKAGE, status())
    left = sorted(p for p in installed["files"]
                  if os.path.lexists(p) and p not in installed["existed"])
    assert not left, "left behind by apt-get remove: %s" % left
    for path in (PACKAGE_DIR, CONF, PLUGINS + "/DECPlugin", LIBRARY):
        assert not os.path.lexists(path), path
    assert not ldconfig_has("libDECFilters.so")
    gone = run(["/usr/bin/python3", "-c", "import vtkdec"], cwd=tmp_path, check=False)
    assert gone.returncode != 0 and "No module named 'vtkdec'" in gone.stderr, gone.stderr
