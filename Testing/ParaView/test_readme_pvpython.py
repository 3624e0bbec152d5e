# SPDX-License-Identifier: BSD-3-Clause
"""The pvpython example of README.md works from any folder and prints what the
README says it prints.

Run with pvpython (under Xvfb: the example renders)::

    xvfb-run -a pvpython --dr Testing/ParaView/test_readme_pvpython.py

It takes the README's ```python block that loads the plugin, writes it to a new
temporary folder and runs it there with pvpython, with VTKDEC_SOURCE_DIR and
VTKDEC_BUILD_DIR set as the README tells users to. It checks the printed lines
against the README's ```text block that follows, and the values themselves:
the torus has Euler characteristic 0, and the heat flow shrinks the range of z
symmetrically. Exit code 1 on any failure.

Environment: VTKDEC_SOURCE_DIR (default: two folders up from this file) and
VTKDEC_BUILD_DIR (default: its build/ folder).
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.environ.get("VTKDEC_SOURCE_DIR") or os.path.normpath(
    os.path.join(HERE, os.pardir, os.pardir))
BUILD_DIR = os.environ.get("VTKDEC_BUILD_DIR") or os.path.join(SOURCE_DIR, "build")


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def readme_example():
    """(the python block that calls LoadPlugin, the text block right after it)."""
    with open(os.path.join(SOURCE_DIR, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    blocks = re.findall(r"^```(\w*)\n(.*?)^```$", readme, flags=re.S | re.M)
    for k, (language, code) in enumerate(blocks):
        if language == "python" and "LoadPlugin(" in code:
            after = blocks[k + 1] if k + 1 < len(blocks) else ("", "")
            if after[0] != "text":
                fail("README.md: no ```text block of the printed result after the pvpython example")
            return code, after[1]
    fail("README.md has no ```python block that calls LoadPlugin")


def main():
    code, printed = readme_example()
    pvpython = shutil.which("pvpython")
    if not pvpython:
        fail("pvpython not on PATH")
    plugin = os.path.join(BUILD_DIR, "lib", "paraview-plugins", "DECPlugin", "DECPlugin.so")
    if not os.path.exists(plugin):
        fail("plugin not found at %s (set VTKDEC_BUILD_DIR)" % plugin)
    folder = tempfile.mkdtemp(prefix="vtkdec_readme_")
    try:
        script = os.path.join(folder, "script.py")
        with open(script, "w") as f:
            f.write(code)
        env = dict(os.environ, VTKDEC_SOURCE_DIR=SOURCE_DIR, VTKDEC_BUILD_DIR=BUILD_DIR)
        proc = subprocess.run([pvpython, "--dr", script], cwd=folder, env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              universal_newlines=True, timeout=120)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    print(proc.stdout)
    if proc.returncode != 0:
        fail("the README example exited with %d in %s:\n%s"
             % (proc.returncode, folder, proc.stderr[-3000:]))
    lines = [line for line in proc.stdout.splitlines() if line.strip()]
    expected = [line for line in printed.splitlines() if line.strip()]
    if lines != expected:
        fail("the README example printed %s; README.md says %s" % (lines, expected))
    # The values themselves, independently of the README's text.
    if lines[0] != "Euler characteristic: 0":
        fail("a torus has Euler characteristic 0: %r" % lines[0])
    numbers = [float(x) for x in re.findall(r"-?\d+\.\d+", lines[1])]
    if len(numbers) != 4:
        fail("no heat and z ranges in %r" % lines[1])
    heat_min, heat_max, z_min, z_max = numbers
    if not (z_min < heat_min < 0.0 < heat_max < z_max and abs(heat_min + heat_max) < 1e-3):
        fail("heat range %s is not a symmetric contraction of z's %s"
             % ((heat_min, heat_max), (z_min, z_max)))
    print("PASS: the README's pvpython example runs from %s and prints %s" % (folder, lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
