"""A real pair: SCAPE mesh000 -> mesh001 of the Surface Correspondence Benchmark (../shared/data,
or $SYMAXIS_DATA_DIR; skipped when absent). The module's map is the CLI's, file for file, and its
evaluation gives the CLI's figures (test python_scape)."""

import numpy as np
import pytest

import symaxis
import symaxis_test_support as support


@pytest.fixture(scope="module")
def scape():
    a = support.require_data("klf11/SCAPE/Meshes/mesh000.off")
    b = support.require_data("klf11/SCAPE/Meshes/mesh001.off")
    out = support.work_dir("scape") / "mesh000_to_mesh001"
    support.run_cli("map", a, b, "-o", out, "--quiet")
    ev = out.parent / "eval"
    support.run_cli("eval", a, b, out / "p2p.txt", "--out", ev, "--quiet")
    A, B = symaxis.read_mesh(str(a)), symaxis.read_mesh(str(b))
    return {"out": out, "eval": ev, "A": A, "B": B, "map": symaxis.find_surface_correspondence(A, B)}


def test_map_is_the_cli_map(scape):
    c, out = scape["map"], scape["out"]
    np.testing.assert_array_equal(c.p2p, np.loadtxt(out / "p2p.txt", dtype=np.int64))
    assert support.map_txt_lines(c) == (out / "map.txt").read_text().splitlines()
    assert support.without_timings(c.summary()) == support.without_timings(support.read_json(out / "summary.json"))
    assert len(c.p2p) == 12500 and c.method in ("symaxis", "bim")


def test_evaluation_gives_the_cli_figures(scape):
    js = support.read_json(scape["eval"] / "eval.json")
    r = symaxis.evaluate(scape["map"].p2p, scape["A"], scape["B"])  # identity ground truth, 400 pairs, heat
    for k in ("ground_truth", "pairs", "geodesics", "number_of_ground_truth_pairs", "number_of_pairs",
              "sqrt_target_area", "mean", "median", "fraction_below"):
        assert r[k] == js[k], k
    # a good map of two poses of one person
    assert r["fraction_below"]["0.25"] > 0.9
