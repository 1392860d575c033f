"""The Python module on a generated pair: its maps, axes, alignments, transfers and evaluations are
those of the C++ code, checked against the symaxis program on the same files (test python_module)."""

import os
import pathlib
import re
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import symaxis
import symaxis_test_support as support

VERTICES = 3000  # the generated meshes (2562 vertices) are their own work meshes


@pytest.fixture(scope="module")
def pair():
    d = support.work_dir("module")
    a, b, gt = support.generated_pair(d)
    return {"dir": d, "a": str(a), "b": str(b), "gt": str(gt)}


@pytest.fixture(scope="module")
def meshes(pair):
    return symaxis.read_mesh(pair["a"]), symaxis.read_mesh(pair["b"])


@pytest.fixture(scope="module")
def analyses(meshes):
    return (symaxis.analyze(meshes[0], number_of_work_vertices=VERTICES),
            symaxis.analyze(*meshes[1], number_of_work_vertices=VERTICES))


def cli_map(pair, name, *options):
    out = pair["dir"] / name
    support.run_cli("map", pair["a"], pair["b"], "-o", out, "--quiet", "--vertices", VERTICES, *options)
    return out


def assert_same_map(c, out):
    """c's columns are the CLI's map.txt, p2p.txt and summary.json, to the last digit written."""
    np.testing.assert_array_equal(c.p2p, np.loadtxt(out / "p2p.txt", dtype=np.int64))
    assert support.map_txt_lines(c) == (out / "map.txt").read_text().splitlines()
    assert support.without_timings(c.summary()) == support.without_timings(support.read_json(out / "summary.json"))
    # the quality: the object of summary.json, and vertex_quality.txt to the digits written
    assert c.quality == c.summary()["quality"] and c.verdict == c.quality["verdict"]
    assert c.reasons == c.quality["reasons"] and (c.verdict == "good") == (not c.reasons)
    q = np.loadtxt(out / "vertex_quality.txt")
    assert c.vertex_quality.shape == q.shape == c.p2p.shape
    np.testing.assert_allclose(c.vertex_quality, q, rtol=1e-5, atol=1e-6)
    assert c.vertex_quality.min() >= 0 and c.vertex_quality.max() <= 1


def test_read_mesh_indexes_the_file(pair, meshes):
    (Va, Fa), (Vb, Fb) = meshes
    assert Va.dtype == np.float64 and Va.shape == (2562, 3) and Fa.dtype == np.int64 and Fa.shape == (5120, 3)
    assert Vb.shape == (2563, 3)  # the unused first point of the file is a row of V
    np.testing.assert_array_equal(Vb[0], [10, 10, 10])
    assert 0 not in Fb
    lines = pathlib.Path(pair["b"]).read_text().split("\n")
    np.testing.assert_array_equal(Vb[5], [float(x) for x in lines[2 + 5].split()])
    # the triangles of the file (same orientation: the generated surface is outward already)
    file_faces = np.loadtxt(pair["b"], skiprows=2 + len(Vb), dtype=np.int64)[:, 1:]
    np.testing.assert_array_equal(Fb, file_faces)
    assert not Va.flags.writeable and not Fa.flags.writeable
    with pytest.raises(ValueError):
        Va[0, 0] = 1.0


def test_map_equals_the_cli(pair, meshes):
    c = symaxis.find_surface_correspondence(*meshes, number_of_work_vertices=VERTICES)
    assert_same_map(c, cli_map(pair, "cli_map"))
    assert c.method in ("symaxis", "bim") and c.method == c.summary()["method"]
    assert len(c.p2p) == len(meshes[0][0]) and c.p2p.dtype == np.int64
    assert c.faces.max() < len(meshes[1][1]) and c.barycentric.shape == (len(c.p2p), 3)
    np.testing.assert_allclose(c.barycentric.sum(axis=1), 1.0, atol=1e-9)
    # the image of each vertex is inside its face, and p2p is a corner of that face
    Fb = meshes[1][1]
    assert all(c.p2p[i] in Fb[c.faces[i]] for i in range(0, len(c.p2p), 7))
    assert set(c.timings) >= {"A: work mesh", "B: symmetry axes", "axis alignment"}


def test_symmetry_axis_map_equals_the_cli(pair, analyses):
    # the analyses reused, without the fallback: the symmetry-axis map itself
    c = symaxis.find_surface_correspondence(*analyses, blended_intrinsic_map_fallback=False)
    assert c.method == "symaxis" and c.bim_confidence is None and c.map_disagreement is None
    assert_same_map(c, cli_map(pair, "cli_no_fallback", "--no-fallback"))
    s = c.summary()
    assert c.feature_pairs.shape == (s["number_of_feature_correspondences"], 2)
    assert c.feature_pairs.tolist() == [[f["source"], f["target"]] for f in s["feature_correspondences"]]
    assert c.axis_correspondences.tolist() == s["axis_correspondences"]
    ax, bx = c.axes
    assert ax.kind == s["axis_kinds"][0] and bx.kind == s["axis_kinds"][1]


def test_refinement_parameters_equal_the_cli_options(pair, analyses):
    c = symaxis.find_surface_correspondence(*analyses, blended_intrinsic_map_fallback=False,
                                            number_of_refinement_iterations=0, extremity_refit_radius=0.0)
    assert_same_map(c, cli_map(pair, "cli_no_refinement", "--no-fallback", "--refinement", 0, "--extremity-refit", 0))


def test_blended_intrinsic_map_equals_the_cli(pair, meshes, analyses):
    c = symaxis.blended_intrinsic_map(*meshes, number_of_work_vertices=VERTICES)
    assert c.method == "bim" and c.axes is None and c.feature_pairs.shape == (0, 2)
    assert_same_map(c, cli_map(pair, "cli_bim", "--method", "bim"))
    # on the analyses: their work meshes and conformal surfaces, the same map
    np.testing.assert_array_equal(symaxis.blended_intrinsic_map(*analyses).p2p, c.p2p)


def test_copies_of_the_arrays_give_the_same_map(meshes, analyses):
    # arrays the module did not make are read as a file would be: the same mesh here
    copies = [(np.array(V), np.array(F)) for V, F in meshes]
    c = symaxis.find_surface_correspondence(*copies, number_of_work_vertices=VERTICES,
                                            blended_intrinsic_map_fallback=False)
    d = symaxis.find_surface_correspondence(*analyses, blended_intrinsic_map_fallback=False)
    np.testing.assert_array_equal(c.p2p, d.p2p)
    assert c.summary()["source"] == "" and d.summary()["source"].endswith("legs_a.off")


def test_saved_analysis_gives_the_same_map(pair, meshes, analyses):
    d = pair["dir"]
    paths = [str(d / ("saved_%d.analysis" % k)) for k in range(2)]
    for a, p in zip(analyses, paths):
        a.save(p)
    loaded = [symaxis.load_analysis(p, m, number_of_work_vertices=VERTICES) for p, m in zip(paths, meshes)]
    assert [len(x.axes) for x in loaded] == [len(x.axes) for x in analyses]
    c = symaxis.find_surface_correspondence(*loaded)
    e = symaxis.find_surface_correspondence(*analyses)
    np.testing.assert_array_equal(c.p2p, e.p2p)
    assert support.map_txt_lines(c) == support.map_txt_lines(e)
    # another surface, other parameters, a damaged file: refused with the reason
    with pytest.raises(ValueError, match="other_input"):
        symaxis.load_analysis(paths[0], meshes[1], number_of_work_vertices=VERTICES)
    with pytest.raises(ValueError, match="other_parameters"):
        symaxis.load_analysis(paths[0], meshes[0], number_of_work_vertices=VERTICES - 1)
    data = pathlib.Path(paths[0]).read_bytes()
    pathlib.Path(paths[0]).write_bytes(data[:len(data) // 2])
    with pytest.raises(ValueError, match="truncated"):
        symaxis.load_analysis(paths[0], meshes[0], number_of_work_vertices=VERTICES)


def test_results_do_not_depend_on_threads(meshes, analyses):
    one = symaxis.find_surface_correspondence(*analyses, blended_intrinsic_map_fallback=False, threads=1)
    every = symaxis.find_surface_correspondence(*analyses, blended_intrinsic_map_fallback=False)
    np.testing.assert_array_equal(one.p2p, every.p2p)
    np.testing.assert_array_equal(one.barycentric, every.barycentric)


def test_gil_is_released_during_computation(meshes):
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.01)

    t = threading.Thread(target=tick)
    start = time.perf_counter()
    t.start()
    try:
        symaxis.analyze(meshes[0], number_of_work_vertices=VERTICES, threads=1)
    finally:
        done.set()
        t.join()
    seconds = time.perf_counter() - start
    # the other thread ran all along (at 100 Hz), not only before and after the call
    assert seconds > 0.2 and len(ticks) > 0.5 * seconds / 0.01


def test_axes_equal_the_cli(pair, meshes, analyses):
    axes = symaxis.extract_symmetry_axes(*meshes[0], number_of_work_vertices=VERTICES)
    out = pair["dir"] / "cli_axes"
    support.run_cli("axes", pair["a"], "-o", out, "--quiet", "--vertices", VERTICES)
    js = support.read_json(out / "axes.json")
    assert len(axes) == len(js["axes"]) == 2
    for a, j in zip(axes, js["axes"]):
        assert a.kind == j["kind"] == "extrinsic"
        assert a.quality == j["quality"] and a.length == j["length"]
        assert a.vertices.tolist() == j["input_vertex_ids"]
        np.testing.assert_array_equal(a.points, np.array(j["points"]))
        assert list(a.plane["normal"]) + [a.plane["offset"]] == j["plane"] and a.plane["delta"] == j["delta"]
    np.testing.assert_array_equal(axes[0].symmetry_map, np.loadtxt(out / "symmetry_map.txt", dtype=np.int64))
    # the analysis finds the same axes (same work mesh, same defaults)
    assert [a.vertices.tolist() for a in analyses[0].axes] == [a.vertices.tolist() for a in axes]
    # a reflection: the map is an involution on the file's vertices
    m = axes[0].symmetry_map
    assert np.mean(m[m] == np.arange(len(m))) > 0.9


def test_alignment_is_that_of_the_map(analyses):
    al = symaxis.align_symmetry_axes(*analyses)
    c = symaxis.find_surface_correspondence(*analyses, blended_intrinsic_map_fallback=False)
    s = c.summary()
    assert (al.axis_a, al.axis_b, al.cost) == (s["axis_a"], s["axis_b"], s["alignment_cost"])
    assert al.reversed == (s["direction"] == "backwards")
    assert al.turned_by_curvature == s["direction_turned_by_curvature"]
    # the curvature check off: the direction of the larger score Q among the candidates
    whole = symaxis.align_symmetry_axes(*analyses, curvature_direction_margin=1.0)
    assert not whole.turned_by_curvature
    assert whole.score == max(c["score"] for c in whole.candidates)
    # with the fallback, the distance between the two maps is reported, as in the CLI's summary
    kept = symaxis.find_surface_correspondence(*analyses)
    assert kept.map_disagreement == pytest.approx(kept.summary()["map_disagreement"], rel=1e-9)
    assert kept.map_disagreement >= 0
    with pytest.raises(TypeError, match="unexpected keyword argument 'fallback_disagreement'"):
        symaxis.align_symmetry_axes(*analyses, fallback_disagreement=0.1)
    assert al.vertex_pairs.tolist() == s["axis_correspondences"]
    assert len(al.candidates) == 2 * 2 * 2  # every pair of axes, both directions
    # through landmarks: three of the pairs found give an alignment of the same axes
    landmarks = al.vertex_pairs[[0, len(al.vertex_pairs) // 3, 2 * len(al.vertex_pairs) // 3]]
    lm = symaxis.align_symmetry_axes(*analyses, axis_landmarks=landmarks)
    assert (lm.axis_a, lm.axis_b) == (al.axis_a, al.axis_b) and len(lm.vertex_pairs) > 10


def test_transfer_equals_the_cli(pair, meshes):
    c = symaxis.find_surface_correspondence(*meshes, number_of_work_vertices=VERTICES)
    out = cli_map(pair, "cli_transfer_map")
    d = pair["dir"]
    Va, Vb = meshes[0][0], meshes[1][0]
    # scalars pushed from A onto B and pulled from B back onto A, as symaxis transfer computes them
    # (from map.txt, whose weights have 9 digits: equal to about 1e-8)
    np.savetxt(d / "scalars_a.txt", Va[:, 0], fmt="%.17g")
    np.savetxt(d / "scalars_b.txt", Vb[:, 1], fmt="%.17g")
    support.run_cli("transfer", out / "map.txt", pair["a"], pair["b"], "--scalars", d / "scalars_a.txt",
                    "-o", d / "pushed.ply", "--quiet")
    support.run_cli("transfer", out / "map.txt", pair["a"], pair["b"], "--scalars", d / "scalars_b.txt", "--pull",
                    "-o", d / "pulled.ply", "--quiet")
    pushed = symaxis.transfer(c, Va[:, 0])
    pulled = symaxis.transfer(c, Vb[:, 1], pull=True)
    assert pushed.shape == (len(Vb),) and pulled.shape == (len(Va),)
    np.testing.assert_allclose(pushed, np.loadtxt(d / "pushed.txt"), rtol=0, atol=1e-6)
    np.testing.assert_allclose(pulled, np.loadtxt(d / "pulled.txt"), rtol=0, atol=1e-6)
    # columns are carried together; nearest keeps the dtype; pull nearest is p2p itself
    colours = symaxis.transfer(c, np.column_stack([Va[:, 0], Va[:, 1], Va[:, 2]]))
    np.testing.assert_allclose(colours[:, 0], pushed)
    labels = (Vb[:, 2] > 0).astype(np.int32)
    pulled_labels = symaxis.transfer(c, labels, mode="nearest", pull=True)
    assert pulled_labels.dtype == np.int32
    np.testing.assert_array_equal(pulled_labels, labels[c.p2p])
    names = np.array(["v%d" % i for i in range(len(Va))])
    assert symaxis.transfer(c, names, mode="nearest").shape == (len(Vb),)
    with pytest.raises(ValueError, match="one row per vertex of the source"):
        symaxis.transfer(c, Vb[:, 0])
    with pytest.raises(ValueError, match="mode"):
        symaxis.transfer(c, Va[:, 0], mode="cubic")


def test_evaluate_equals_the_cli(pair, meshes):
    c = symaxis.find_surface_correspondence(*meshes, number_of_work_vertices=VERTICES)
    out = cli_map(pair, "cli_eval_map")
    for geodesics in ("heat", "dijkstra"):
        ev = pair["dir"] / ("cli_eval_" + geodesics)
        support.run_cli("eval", pair["a"], pair["b"], out / "p2p.txt", "--gt-map", pair["gt"], "--geodesics", geodesics,
                        "--out", ev, "--quiet")
        js = support.read_json(ev / "eval.json")
        mine = symaxis.evaluate(c.p2p, *meshes, ground_truth=pair["gt"], geodesics=geodesics)
        for k in ("ground_truth", "pairs", "number_of_ground_truth_pairs", "number_of_pairs", "sqrt_target_area",
                  "mean", "median", "fraction_below"):
            assert mine[k] == js[k], k
        errors = np.loadtxt(ev / "errors.csv", delimiter=",", skiprows=1)
        np.testing.assert_array_equal(mine["evaluated_pairs"], errors[:, :2].astype(np.int64))
        np.testing.assert_allclose(mine["errors"], errors[:, 2], rtol=1e-8)
    # the ground truth as an array, all pairs; a correspondence directly (its exact images)
    gt = np.loadtxt(pair["gt"], dtype=np.int64)
    every = symaxis.evaluate(c.p2p, *meshes, ground_truth=gt, pairs="all")
    assert every["number_of_pairs"] == len(gt) and every["curve"].shape == (51, 2)
    exact = symaxis.evaluate(c, ground_truth=gt, pairs="all")
    assert exact["mean"] <= every["mean"] + 0.01
    with pytest.raises(ValueError, match="identity ground truth does not apply"):
        symaxis.evaluate(c)


def test_parameters_are_the_settings_defaults():
    p = symaxis.parameters()
    # the CLI shows the same defaults, taken from the same settings structs
    help_map = support.run_cli("help", "map").stdout
    help_axes = support.run_cli("help", "axes").stdout

    def default(text, option):
        m = re.search(r"--%s\s.*?\(default: ([^)]+)\)" % re.escape(option), re.sub(r"\n\s+", " ", text))
        return m.group(1)

    assert str(p["number_of_work_vertices"]) == default(help_map, "vertices")
    assert p["wrap_mode"] == default(help_map, "wrap")
    assert str(p["maximum_number_of_candidate_maps"]) == default(help_map, "candidates")
    assert str(p["number_of_refinement_iterations"]) == default(help_map, "refinement")
    assert p["refinement_scale_stiffness"] == float(default(help_map, "refinement-stiffness"))
    assert p["refinement_scale_radius"] == float(default(help_map, "refinement-scale-radius"))
    assert p["extremity_refit_radius"] == float(default(help_map, "extremity-refit"))
    assert p["symmetry_threshold"] == float(default(help_axes, "threshold"))
    assert p["blended_intrinsic_map_fallback"] is True and p["axis_landmarks"] == []
    assert set(symaxis.parameters("analyze")) < set(p)
    assert "gap_cost" not in symaxis.parameters("analyze") and "gap_cost" in symaxis.parameters("align_symmetry_axes")
    assert "number_of_work_vertices=10000" in symaxis.analyze.__doc__


def test_every_named_parameter_is_a_keyword_argument():
    root = pathlib.Path(__file__).resolve().parents[3]
    text = (root / "include/CGAL/Symmetry_axis_correspondence/parameters.h").read_text()
    names = set(re.findall(r"^CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER\((\w+)\)", text, re.M))
    # not exposed: a work-mesh vertex (the user knows only the input's), C++ output iterators
    # (the results carry the timings), and the settings of the quality measures (the results carry
    # the quality with its defaults, as symaxis map writes it)
    not_exposed = {"first_sample", "plane_candidates_output", "timings_output", "number_of_quality_samples",
                   "coverage_share", "quality_distortion_scale"}
    assert names - not_exposed == set(symaxis.parameters())


def test_keyword_arguments_are_checked(meshes, analyses):
    with pytest.raises(TypeError, match="unexpected keyword argument 'number_of_vertices'"):
        symaxis.analyze(meshes[0], number_of_vertices=100)
    with pytest.raises(TypeError, match="unexpected keyword argument 'gap_cost'"):
        symaxis.analyze(meshes[0], gap_cost=1.0)
    with pytest.raises(ValueError, match="number_of_work_vertices expects an integer"):
        symaxis.analyze(meshes[0], number_of_work_vertices=2.5)
    with pytest.raises(ValueError, match="wrap_mode expects one of 'never', 'auto', 'always'"):
        symaxis.analyze(meshes[0], wrap_mode="sometimes")
    with pytest.raises(ValueError, match="threads expects an integer >= 1"):
        symaxis.analyze(meshes[0], threads=0)
    with pytest.raises(ValueError, match="parameter of the per-surface analysis"):
        symaxis.find_surface_correspondence(*analyses, number_of_work_vertices=500)
    with pytest.raises(TypeError, match="must be a \\(V, F\\) tuple or a symaxis.Analysis"):
        symaxis.find_surface_correspondence("legs_a.off", analyses[1])


def test_installed_module_imports(tmp_path):
    cmake, build = os.environ.get("CMAKE_COMMAND"), os.environ.get("SYMAXIS_BINARY_DIR")
    if not cmake or not build:
        pytest.skip("CMAKE_COMMAND and SYMAXIS_BINARY_DIR are set by CTest")
    prefix = tmp_path / "prefix"
    r = subprocess.run([cmake, "--install", build, "--prefix", str(prefix)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    found = list(prefix.glob("lib/python*/site-packages/symaxis*.so"))
    assert len(found) == 1, "the module is not in the prefix's site-packages: %s" % list(prefix.rglob("symaxis*"))
    env = dict(os.environ, PYTHONPATH=str(found[0].parent))
    r = subprocess.run([sys.executable, "-c", "import symaxis; print(symaxis.__file__)"], capture_output=True,
                       text=True, env=env)
    assert r.returncode == 0 and r.stdout.startswith(str(prefix)), r.stdout + r.stderr
