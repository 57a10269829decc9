# SPDX-FileCopyrightText: Copyright (c) 2026 the AdaptiveVolume developers
# SPDX-License-Identifier: BSD-3-Clause
"""A PyPI vtk wheel trimmed to what the package and the benchmark import: their vtkmodules, the
modules those load in turn, the shared libraries all of them need, and vtkmodules' Python
helpers. The GPU run (run-benchmark-gpu.sh) takes it to a machine that has no VTK and takes
few files along: the whole wheel unpacks to some 600 MB.

Usage: avr_trim_vtk.py WHEEL OUT.tar.xz"""
import glob
import io
import os
import re
import subprocess
import sys
import tarfile
import tempfile
import zipfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
# The Python files whose vtkmodules imports are the bundle's roots.
IMPORTERS = ("Python/adaptivevolume/*.py", "Testing/Benchmarks/avr_benchmark*.py")
# Pure Python helpers of vtkmodules that the importers use (numpy_support).
HELPERS = ("vtkmodules/__init__.py", "vtkmodules/util/")
MODULE = re.compile(r"\bvtkmodules\.(vtk\w+)")


def imported_modules():
    names = set()
    for pattern in IMPORTERS:
        for path in glob.glob(os.path.join(ROOT, pattern)):
            with open(path) as f:
                names.update(MODULE.findall(f.read()))
    return names


def needed(path):
    """The shared libraries an ELF file names (its DT_NEEDED entries)."""
    out = subprocess.run(["readelf", "-d", path], check=True, capture_output=True, text=True)
    return re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out.stdout)


def main(wheel, out):
    archive = zipfile.ZipFile(wheel)
    members = {os.path.basename(n): n for n in archive.namelist()
               if n.startswith("vtkmodules/") and n.count("/") == 1}
    wrappers = {n.split(".")[0]: n for n in members if ".cpython-" in n}
    roots = imported_modules()
    missing = roots - set(wrappers)
    if missing:
        raise SystemExit("%s has no modules %s" % (wheel, ", ".join(sorted(missing))))
    # A wrapped module loads the wrapped modules of the libraries it links: follow both.
    keep, todo = set(), [wrappers[m] for m in sorted(roots)]
    with tempfile.TemporaryDirectory() as scratch:
        while todo:
            name = todo.pop()
            if name in keep:
                continue
            keep.add(name)
            path = archive.extract(members[name], scratch)
            for lib in needed(path):
                if lib in members:
                    todo.append(lib)
                    module = re.match(r"lib(vtk\w+?)(-[\d.]+)?\.so", lib)
                    if module and module.group(1) in wrappers:
                        todo.append(wrappers[module.group(1)])
    files = [members[n] for n in sorted(keep)]
    files += [n for n in archive.namelist() if n.startswith(HELPERS) and not n.endswith("/")]
    with tarfile.open(out, "w:xz", preset=6) as tar:
        for name in files:
            data = archive.read(name)
            info = tarfile.TarInfo(name)
            info.size, info.mode = len(data), 0o755
            tar.addfile(info, io.BytesIO(data))
    size = sum(archive.getinfo(n).file_size for n in files)
    print("%s: %d files of %s (%.0f MB), %.1f MB compressed; modules: %s" % (
        out, len(files), os.path.basename(wheel), size / 1e6, os.path.getsize(out) / 1e6,
        ", ".join(sorted(n.split(".")[0] for n in keep if n in wrappers.values()))))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2])
