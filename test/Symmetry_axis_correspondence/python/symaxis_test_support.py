"""Shared helpers of the Python module's tests: settings, generated meshes, the symaxis program.

The tests run under CTest (label python) with the environment it sets: PYTHONPATH (the build
tree's python/ folder), SYMAXIS_EXECUTABLE (the symaxis program, for the comparisons with the
CLI), SYMAXIS_DEFAULT_DATA_DIR (the CMake setting SYMAXIS_DATA_DIR; the environment variable
SYMAXIS_DATA_DIR overrides it, as for the C++ tests), SYMAXIS_TEST_WORK_DIR (scratch folder),
SYMAXIS_BINARY_DIR (the build folder) and CMAKE_COMMAND.
"""

import json
import os
import pathlib
import subprocess
import tempfile

import numpy as np
import pytest


def data_dir():
    """The shared data folder ($SYMAXIS_DATA_DIR, else the CMake setting), or None when absent."""
    d = os.environ.get("SYMAXIS_DATA_DIR") or os.environ.get("SYMAXIS_DEFAULT_DATA_DIR")
    if not d:
        d = str(pathlib.Path(__file__).resolve().parents[3] / ".." / "shared" / "data")
    return pathlib.Path(d) if pathlib.Path(d).is_dir() else None


def require_data(relative):
    """The path of `relative` in the data folder, or skips the test with a clear message."""
    d = data_dir()
    if d is None:
        pytest.skip("shared data folder absent (set SYMAXIS_DATA_DIR): skipping " + relative)
    p = d / relative
    if not p.exists():
        pytest.skip("missing data file " + str(p))
    return p


def work_dir(name):
    """A scratch folder for one test."""
    root = os.environ.get("SYMAXIS_TEST_WORK_DIR") or os.path.join(tempfile.gettempdir(), "symaxis_python_tests")
    p = pathlib.Path(root) / name
    p.mkdir(parents=True, exist_ok=True)
    return p


def cli():
    """The symaxis program, or skips the test."""
    exe = os.environ.get("SYMAXIS_EXECUTABLE")
    if not exe or not os.path.exists(exe):
        pytest.skip("the symaxis program is not available (SYMAXIS_EXECUTABLE)")
    return exe


def run_cli(*args, expect=0):
    """Runs symaxis ARGS; returns the completed process (stdout and stderr as text)."""
    r = subprocess.run([cli()] + [str(a) for a in args], capture_output=True, text=True)
    assert r.returncode == expect, "symaxis %s: exit %d\n%s\n%s" % (" ".join(map(str, args)), r.returncode,
                                                                    r.stdout, r.stderr)
    return r


def read_json(path):
    with open(path) as f:
        return json.load(f)


def icosphere(levels):
    """Vertices (on the unit sphere) and triangles of an icosahedron subdivided `levels` times."""
    t = (1.0 + 5.0 ** 0.5) / 2.0
    p = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
         [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]
    f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2],
         [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11],
         [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    p = [list(np.array(q, float) / np.linalg.norm(q)) for q in p]
    for _ in range(levels):
        mid = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                m = np.add(p[a], p[b])
                p.append(list(m / np.linalg.norm(m)))
                mid[key] = len(p) - 1
            return mid[key]

        g = []
        for a, b, c in f:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            g += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        f = g
    return np.array(p), np.array(f, dtype=np.int64)


def four_legged(levels=4, body=(1.3, 0.75, 0.65), leg_length=1.1, sigma=0.03):
    """The four-legged shape of the C++ tests (four_legged_shape.h): an ellipsoidal body with four
    legs, a radial graph over the sphere (closed, genus zero), mirror-symmetric in x and in y."""
    u, f = icosphere(levels)
    legs = np.array([[0.8 * sx, 0.45 * sy, -1.0] for sx, sy in ((1, 1), (1, -1), (-1, 1), (-1, -1))])
    legs /= np.linalg.norm(legs, axis=1)[:, None]
    a, b, c = body
    r = 1.0 / np.sqrt((u[:, 0] / a) ** 2 + (u[:, 1] / b) ** 2 + (u[:, 2] / c) ** 2)
    r += leg_length * np.exp(-(1.0 - u @ legs.T) / sigma).sum(axis=1)
    return u * r[:, None], f


def write_off(path, V, F):
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        for q in V:
            out.write("%.17g %.17g %.17g\n" % tuple(q))
        for t in F:
            out.write("%d %d %d %d\n" % ((len(t),) + tuple(t)))


def generated_pair(folder):
    """Two four-legged shapes of different proportions in OFF files: the source in the generator's
    order; the target with its vertices and faces shuffled and an unused point first (so its file
    ids are not its mesh's). Returns (source file, target file, ground-truth vertex map file)."""
    folder = pathlib.Path(folder)
    Va, Fa = four_legged()
    Vb, Fb = four_legged(body=(1.5, 0.7, 0.6), leg_length=0.9, sigma=0.035)
    rng = np.random.default_rng(7)
    perm = rng.permutation(len(Vb))  # file row 1 + k holds generated vertex perm[k]
    inv = np.empty_like(perm)
    inv[perm] = np.arange(len(perm))
    file_b = np.vstack([[[10.0, 10.0, 10.0]], Vb[perm]])
    faces_b = (1 + inv[Fb])[rng.permutation(len(Fb))]
    a, b, gt = folder / "legs_a.off", folder / "legs_b.off", folder / "legs_a_to_b.gt"
    write_off(a, Va, Fa)
    write_off(b, file_b, faces_b)
    np.savetxt(gt, 1 + inv, fmt="%d")
    return a, b, gt


def map_txt_lines(c):
    """The lines of map.txt for the Correspondence c, formatted as the CLI writes them."""
    return ["%d %d %.9g %.9g %.9g" % (c.p2p[i], c.faces[i], w[0], w[1], w[2]) for i, w in enumerate(c.barycentric)]


def without_timings(summary):
    return {k: v for k, v in summary.items() if k not in ("timings", "timings_s")}
