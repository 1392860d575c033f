"""The module's errors: read_input()'s, with the same messages as the symaxis program, raised as
symaxis.InputError with file, line and problem; NoSymmetryError; bad arrays (test python_errors)."""

import os
import pathlib

import numpy as np
import pytest

import symaxis
import symaxis_test_support as support


def write(name, text):
    p = support.work_dir("errors") / name
    p.write_text(text)
    return str(p)


# (file name, content, problem, line, message) as read_input() and the CLI report them
BAD_FILES = [
    ("nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n", "invalid_coordinate", 5,
     "line 5: vertex 2 has a non-finite coordinate"),
    ("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "index_out_of_range", 4,
     "line 4: face 0 refers to vertex 8 but the file has 3 vertices"),
    ("short_face.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n2 0 1\n", "invalid_face", None,
     "face 1 has 2 vertices (at least 3 needed)"),
    ("mesh.xyz", "0 0 0\n", "unknown_format", None, "unknown format 'xyz'"),
    ("empty.off", "", "unreadable_file", None, "the file is empty"),
    ("no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no_faces", None, "points but no faces"),
    ("line.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", "no_faces", None, "degenerate"),
]


@pytest.mark.parametrize("name,text,problem,line,message", BAD_FILES, ids=[b[0] for b in BAD_FILES])
def test_bad_files_raise_input_error(name, text, problem, line, message):
    path = write(name, text)
    with pytest.raises(symaxis.InputError) as info:
        symaxis.read_mesh(path)
    e = info.value
    assert isinstance(e, ValueError)
    assert e.file == path and e.line == line and e.problem == problem
    assert str(e).startswith(path + ": ") and message in str(e)
    # the message is the one the CLI prints after "error: "
    if support.os.environ.get("SYMAXIS_EXECUTABLE"):
        r = support.run_cli("info", path, expect=2)
        assert ("symaxis info: error: " + str(e)) in r.stderr


def test_missing_file():
    with pytest.raises(symaxis.InputError) as info:
        symaxis.read_mesh(pathlib.Path("/no/such/mesh.off"))
    assert info.value.problem == "missing_file" and info.value.line is None
    assert info.value.file == "/no/such/mesh.off" and str(info.value) == "/no/such/mesh.off: no such file"


def test_bad_arrays():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    bad = V.copy()
    bad[2, 1] = np.nan
    with pytest.raises(symaxis.InputError) as info:
        symaxis.analyze(bad, F)
    e = info.value
    assert e.file is None and e.line is None and e.problem == "invalid_coordinate"
    assert str(e) == "vertex 2 has a non-finite coordinate"
    with pytest.raises(symaxis.InputError, match="face 1 refers to vertex 7 but V has 4 vertices") as info:
        symaxis.analyze(V, np.array([[0, 2, 1], [0, 1, 7]]))
    assert info.value.problem == "index_out_of_range"
    with pytest.raises(symaxis.InputError, match="all 1 faces are degenerate") as info:
        symaxis.analyze(V, np.array([[0, 1, 1]]))
    assert info.value.problem == "no_faces" and info.value.file is None
    with pytest.raises(ValueError, match="V must be an n x 3 array"):
        symaxis.analyze(V[:, :2], F)
    with pytest.raises(ValueError, match="F must be an m x 3 array"):
        symaxis.analyze(V, F[:, :2])
    # a valid tetrahedron in arrays is analysed (lists are arrays too)
    a = symaxis.analyze(V.tolist(), F.tolist(), number_of_work_vertices=300)
    assert a.mesh[0].shape == (4, 3) and a.number_of_work_vertices > 100


def test_surface_without_symmetry_raises_no_symmetry_error():
    # a scalene tetrahedron has no reflective symmetry (symaxis axes exits with 3 on it)
    V = np.array([[0, 0, 0], [-0.56, 0.2, -0.5], [0.21, -0.12, 0.87], [0.96, 0.88, 0.99]])
    F = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    assert symaxis.extract_symmetry_axes(V, F, number_of_work_vertices=2000, symmetry_kind_selection="extrinsic") == []
    a = symaxis.analyze(V, F, number_of_work_vertices=2000, symmetry_kind_selection="extrinsic")
    assert a.axes == []
    with pytest.raises(symaxis.NoSymmetryError) as info:
        symaxis.find_surface_correspondence(a, a)
    assert info.value.surface == 0 and "no reflective symmetry axis" in str(info.value)
    with pytest.raises(symaxis.NoSymmetryError):
        symaxis.align_symmetry_axes(a, a)


def test_map_file_errors_name_the_line():
    V, F = symaxis.read_mesh(write("octa.off", "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                                   "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n"))
    gt = write("octa_range.gt", "0\n1\n2\n3\n4\n9\n")
    with pytest.raises(symaxis.InputError) as info:
        symaxis.evaluate(np.arange(6), (V, F), (V, F), ground_truth=gt)
    assert info.value.file == gt and info.value.line == 6 and info.value.problem == "index_out_of_range"
    assert "vertex 9 is outside [0, 6)" in str(info.value)
    with pytest.raises(ValueError, match="p2p has 5 entries for 6 source vertices"):
        symaxis.evaluate(np.arange(5), (V, F), (V, F))
    # the identity map is exact, with either metric
    for geodesics in ("heat", "dijkstra"):
        r = symaxis.evaluate(np.arange(6), (V, F), (V, F), geodesics=geodesics)
        assert r["ground_truth"] == "identity" and r["number_of_pairs"] == 6 and r["mean"] == 0
    # the mirror map x -> -x against feature rows (0 <-> 1 mirrors, 2 and 3 on the axis, as the CLI
    # test's octa.pid and octa.sym.info): wrong, but right when flips are tolerated
    pid = write("octa.pid", "0 0 0 0\n1 0 0 0\n2 0 0 0\n4 0 0 0\n")
    sym = write("octa.sym.info", "0 1\n2\n3\n")
    flip = np.array([1, 0, 2, 3, 4, 5])
    r = symaxis.evaluate(flip, (V, F), (V, F), ground_truth=(pid, pid), sym_info=sym, geodesics="dijkstra")
    assert r["ground_truth"] == "rows" and r["number_of_pairs"] == 4 and r["mean"] > 0
    assert r["flip_tolerant"]["mean"] == 0
    r = symaxis.evaluate(flip, (V, F), (V, F), sym_map=flip, geodesics="dijkstra")
    assert r["mean"] > 0 and r["flip_tolerant"]["mean"] == 0 and len(r["flip_tolerant"]["errors"]) == 6
    with pytest.raises(ValueError, match="sym_info names rows"):
        symaxis.evaluate(flip, (V, F), (V, F), sym_info=sym)


def test_input_error_is_a_value_error_with_documented_attributes():
    e = symaxis.InputError("f.off: line 3: bad", "f.off", 3, "unreadable_file")
    assert isinstance(e, ValueError) and (e.file, e.line, e.problem) == ("f.off", 3, "unreadable_file")
    assert issubclass(symaxis.NoSymmetryError, RuntimeError)
    assert symaxis.InputError.__module__ == "symaxis"
