"""The example examples/Symmetry_axis_correspondence/python/map_and_plot.py runs on CGAL's camel and
cow (Debian's libcgal-demo archive; skipped when it is absent) and draws its figure (test
python_example)."""

import os
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import symaxis_test_support as support

ROOT = pathlib.Path(__file__).resolve().parents[3]
EXAMPLE = ROOT / "examples/Symmetry_axis_correspondence/python/map_and_plot.py"
CGAL_DATA = "/usr/share/doc/libcgal-dev/data.tar.gz"


def run(*args):
    return subprocess.run([sys.executable, str(EXAMPLE)] + [str(a) for a in args], capture_output=True, text=True)


def test_map_and_plot_camel_cow():
    if not os.path.exists(CGAL_DATA):
        pytest.skip("CGAL's data archive %s is absent (Debian: libcgal-demo)" % CGAL_DATA)
    d = support.work_dir("example")
    png = d / "camel_to_cow.png"
    if png.exists():
        png.unlink()
    r = run("-o", png, "--data-dir", d / "cgal_data")
    assert r.returncode == 0, r.stdout + r.stderr
    assert re.search(r"camel\.off -> cow\.off: (symaxis|bim) map kept, confidence 0\.\d+; 9770 vertices mapped onto "
                     r"2904", r.stdout), r.stdout
    assert ("wrote " + str(png)) in r.stdout
    import matplotlib.image
    image = matplotlib.image.imread(str(png))
    assert image.shape[:2] == (500, 1200)
    # both halves hold a coloured mesh on the white background
    for half in (image[:, :600, :3], image[:, 600:, :3]):
        coloured = (half.max(axis=2) - half.min(axis=2)) > 0.15
        assert coloured.mean() > 0.05


def test_map_and_plot_refuses_one_mesh():
    r = run("camel.off")
    assert r.returncode == 2 and "give two meshes" in r.stderr
