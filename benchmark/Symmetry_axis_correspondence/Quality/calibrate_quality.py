#!/usr/bin/env python3
"""Calibration of the map-quality estimate of `symaxis map` against ground truth.

Every pair of pairs_extended.tsv (beside this script) and of BASELINES/pairs_nonisometric.tsv
is mapped with each method (default: `--method symaxis`, which may keep BIM, then
`--method bim`; each map is one data point), then evaluated with the benchmark's metric
(`symaxis eval --geodesics dijkstra --pairs 400`). Per map: the quality object of summary.json
(score, verdict, reasons, measures), the old confidence, the method kept, the true mean error
and fractions within 0.05 / 0.25, the wall time. From these "labelled" maps:

1. Spearman rank correlations with minus the true mean error, of the quality score, of the old
   confidence and of each numeric measure of the quality object (all maps, and the maps of the
   default method alone);
2. per vertex: the AUC of 1 - vertex_quality.txt for flagging the ground-truth points whose error
   exceeds 0.1 (errors.csv source ids joined with the lines of vertex_quality.txt), pooled over
   the maps, and the median of the per-map AUCs;
3. the verdict floors: every map with under 50% of its points within 0.25 is doubtful or failed;
   no map with at least 90% within 0.25 is failed; at least 90% of the maps with >= 90% within
   0.25 and >= 50% within 0.05 are good; every cannot-match pair is doubtful or failed (exit 3,
   no symmetry axis, is told apart too and counted apart);
4. threshold tables: verdicts from the score alone (good if score >= t_good, failed if
   score < t_fail) over a grid, how each floor fares, and which measures alone separate the good
   maps from the bad ones.

The cannot-match set is built into OUT/cannot_match/: a ModelNet chair soup, an icosphere, a
subdivided scalene tetrahedron, the camel without its legs, and the cow with its vertex
positions permuted, each mapped to (or, the last, from) the cow; no ground truth. --check adds
the other gorilla -> person pairs of tosca_nonisometric/test_pairs.txt (default method only),
reported apart: data the thresholds were not chosen on.

usage: calibrate_quality.py SYMAXIS [--out DIR] [--data DIR] [--baselines DIR] [--check]
                            [--methods symaxis,bim] [--only REGEX] [--jobs N]
                            [--resume | --replot] [--results DIR]
Writes OUT/results.json (every row) and OUT/report.md; --results DIR copies report.md into DIR.
--resume keeps the maps (and evaluations) that an earlier run into the same OUT wrote;
--replot runs nothing and writes the report again from OUT/results.json. --jobs N runs N maps
at once, each with --threads 1. --only REGEX keeps the pairs whose name matches. Paths in the
outputs are relative to the data folder (generated meshes: to OUT).
"""
import argparse, json, os, re, shutil, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_methods import read_pairs, run_tool  # noqa: E402

# verdict floors (fractions of the 400 ground-truth points within an error)
BAD_F25 = 0.5        # under this within 0.25: must be doubtful or failed
GOOD_F25 = 0.9       # at least this within 0.25: must not be failed
EXCELLENT_F05 = 0.5  # ... and at least this within 0.05: 90% of them must be good
EXCELLENT_SHARE = 0.9
VERTEX_ERROR = 0.1   # per-vertex AUC: a point is wrong above this error
MEASURES = ["distortion", "coverage", "maximum_area_ratio", "flipped_fraction", "reverse_distance"]
NOT_MEASURES = {"score", "number_of_samples", "seconds"}
GRID = [round(0.05 * k, 2) for k in range(1, 20)]


# ---------------------------------------------------------------------------------------------
# meshes of the cannot-match set

def read_off(path):
    toks = []
    for line in open(path):
        toks += line.split("#")[0].split()
    if not toks[0].startswith("OFF"):
        raise SystemExit("calibrate_quality.py: %s is not an OFF file" % path)
    rest = toks[0][3:]
    toks = ([rest] if rest else []) + toks[1:]
    nv, nf = int(toks[0]), int(toks[1])
    v = np.array(toks[3:3 + 3 * nv], float).reshape(nv, 3)
    faces, k = [], 3 + 3 * nv
    for _ in range(nf):
        n = int(toks[k])
        faces.append([int(x) for x in toks[k + 1:k + 1 + n]])
        k += 1 + n
    return v, faces


def write_off(path, v, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(v), len(faces)))
        for p in v:
            f.write("%.7g %.7g %.7g\n" % tuple(p))
        for fa in faces:
            f.write("%d %s\n" % (len(fa), " ".join(str(int(i)) for i in fa)))


def subdivide(v, faces, n):
    """every triangle cut into n^2 (shared edge points), a closed manifold stays one"""
    index, points, out = {}, [], []

    def vertex(tri, w):
        key = tuple(sorted((t, x) for t, x in zip(tri, w) if x))
        if key not in index:
            index[key] = len(points)
            points.append(sum(x * v[t] for t, x in key) / n)
        return index[key]

    for tri in faces:
        g = {(i, j): vertex(tri, (n - i - j, i, j)) for i in range(n + 1) for j in range(n + 1 - i)}
        for i in range(n):
            for j in range(n - i):
                out.append([g[i, j], g[i + 1, j], g[i, j + 1]])
                if i + j < n - 1:
                    out.append([g[i + 1, j], g[i + 1, j + 1], g[i, j + 1]])
    return np.array(points), out


def icosphere(n=16):
    """10 n^2 + 2 vertices (n = 16: 2562)"""
    t = (1 + 5 ** 0.5) / 2
    v = np.array([(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
                  (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)], float)
    f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2],
         [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5],
         [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    p, f = subdivide(v, f, n)
    return p / np.linalg.norm(p, axis=1)[:, None], f


def scalene_tetrahedron(n=40):
    """edges 0.48, 0.66, 0.92, 1.24, 1.48, 1.76 (each at least 19% longer than the last);
    2 n^2 + 2 vertices (n = 40: 3202)"""
    v = np.array([(0, 0, 0), (0.82, 0.55, 1.1), (0.9, 0.16, 0.83), (1.16, 1.04, 0.82)])
    f = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
    if np.linalg.det(v[1:] - v[0]) > 0:  # outward normals
        f = [[a, c, b] for a, b, c in f]
    return subdivide(v, f, n)


def without_low_faces(v, faces, axis, fraction):
    """faces with a vertex below min + fraction * extent (along axis) removed, unused vertices too"""
    lo, hi = v[:, axis].min(), v[:, axis].max()
    h = lo + fraction * (hi - lo)
    kept = [fa for fa in faces if min(v[i, axis] for i in fa) >= h]
    used = sorted(set(i for fa in kept for i in fa))
    new = {o: k for k, o in enumerate(used)}
    return v[used], [[new[i] for i in fa] for fa in kept]


def cannot_match_jobs(data, out_root):
    """(name, source file, target file, source label, target label); generated files in
    OUT/cannot_match/ (rebuilt when missing)"""
    cm = os.path.join(out_root, "cannot_match")
    os.makedirs(cm, exist_ok=True)
    cow, camel = os.path.join(data, "cgal", "cow.off"), os.path.join(data, "cgal", "camel.off")
    made = {}

    def make(name, build):
        path = os.path.join(cm, name)
        if not os.path.exists(path):
            v, f = build()
            write_off(path + ".tmp", v, f)
            os.replace(path + ".tmp", path)
        made[name] = path
        return path

    def permuted_cow():
        v, f = read_off(cow)
        return v[np.random.default_rng(20).permutation(len(v))], f

    # camel.off stands along +Y (legs at the bottom); below 47% of its height only legs and their
    # stumps remain
    jobs = [("cannot_chair_soup_cow", os.path.join(data, "soups", "modelnet10", "chair_0001.off"), cow,
             "soups/modelnet10/chair_0001.off", "cgal/cow.off"),
            ("cannot_sphere_cow", make("icosphere.off", icosphere), cow, "OUT/cannot_match/icosphere.off",
             "cgal/cow.off"),
            ("cannot_tetrahedron_cow", make("scalene_tetrahedron.off", scalene_tetrahedron), cow,
             "OUT/cannot_match/scalene_tetrahedron.off", "cgal/cow.off"),
            ("cannot_legless_camel_cow",
             make("camel_without_legs.off", lambda: without_low_faces(*read_off(camel), axis=1, fraction=0.47)),
             cow, "OUT/cannot_match/camel_without_legs.off", "cgal/cow.off"),
            ("cannot_cow_permuted_cow", cow, make("cow_permuted.off", permuted_cow), "cgal/cow.off",
             "OUT/cannot_match/cow_permuted.off")]
    return jobs


# ---------------------------------------------------------------------------------------------
# statistics (ties averaged)

def ranks(x):
    u, inv, cnt = np.unique(np.asarray(x, float), return_inverse=True, return_counts=True)
    end = np.cumsum(cnt)
    return (end - (cnt - 1) / 2.0)[inv]


def spearman(x, y):
    """(rho, n) over the finite pairs; rho nan under 3 pairs or a constant side"""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if len(x) < 3:
        return float("nan"), len(x)
    rx, ry = ranks(x), ranks(y)
    rx, ry = rx - rx.mean(), ry - ry.mean()
    den = np.sqrt((rx * rx).sum() * (ry * ry).sum())
    return (float((rx * ry).sum() / den) if den > 0 else float("nan")), len(x)


def auc(score, positive):
    """P(score of a positive > score of a negative), ties half; nan without both classes"""
    score, positive = np.asarray(score, float), np.asarray(positive, bool)
    npos, nneg = int(positive.sum()), int((~positive).sum())
    if npos == 0 or nneg == 0:
        return float("nan")
    r = ranks(score)
    return float((r[positive].sum() - npos * (npos + 1) / 2.0) / (npos * nneg))


# ---------------------------------------------------------------------------------------------
# running

def dataset_of(name):
    for d in ("scape", "tosca_noniso", "tosca", "shrec07", "faust", "lion_cat", "cannot"):
        if name == d or name.startswith(d + "_"):
            return d
    return "other"


def zero_based_rows(path, out_root, data):
    """a 1-based row file (one vertex id a line) as a 0-based one in OUT/gt/ (for --gt-rows)"""
    rel = os.path.relpath(path, data)
    dst = os.path.join(out_root, "gt", rel.replace(os.sep, "__") + ".0based.txt")
    if not os.path.exists(dst):
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        with open(dst + ".tmp", "w") as f:
            for line in open(path):
                t = line.split()
                if t and not line.startswith("#"):
                    f.write("%d\n" % (int(float(t[0])) - 1))
        os.replace(dst + ".tmp", dst)
    return dst


def gt_options(kind, f1, f2, data, out_root):
    if kind == "identity":
        return ["--gt-identity"]
    if kind == "rows":
        return ["--gt-rows", os.path.join(data, f1), os.path.join(data, f2)]
    if kind == "rows_1based":
        return ["--gt-rows", zero_based_rows(os.path.join(data, f1), out_root, data),
                zero_based_rows(os.path.join(data, f2), out_root, data)]
    if kind == "vertex_map":
        return ["--gt-map", os.path.join(data, f1)]
    raise SystemExit("calibrate_quality.py: unknown ground truth kind %s" % kind)


def first_error(p):
    lines = [l for l in (p.stderr + "\n" + p.stdout).splitlines() if l.strip()]
    errs = [l for l in lines if "error" in l.lower()]
    return (errs or lines or ["exit %d" % p.returncode])[0].split("error: ")[-1][:200]


def read_numbers(path):
    return [float(l) for l in open(path) if l.strip() and not l.startswith("#")]


def read_errors(path):
    out = []
    for line in open(path):
        f = line.strip().split(",")
        try:
            out.append((int(f[0]), float(f[2])))
        except (ValueError, IndexError):
            pass
    return out


def run_job(job, a, threads, has_quality):
    d = os.path.join(a.out, job["pair"] + "." + job["method"])
    ed = os.path.join(d, "eval")
    code_file, summary_file = os.path.join(d, "exit_code.txt"), os.path.join(d, "summary.json")
    reuse = False
    if a.resume and os.path.exists(code_file):
        rc = int(open(code_file).read().split()[0])
        reuse = rc != 0 or os.path.exists(summary_file)
        if reuse and rc == 0 and has_quality and "quality" not in json.load(open(summary_file)):
            reuse = False  # mapped by a program without the quality estimate: map again
    row = {k: job[k] for k in ("pair", "set", "dataset", "source", "target", "method")}
    if reuse:
        rc = int(open(code_file).read().split()[0])
        info = json.load(open(os.path.join(d, "run.json"))) if os.path.exists(os.path.join(d, "run.json")) else {}
        seconds, message = info.get("seconds"), info.get("message")
    else:
        if os.path.isdir(d):
            shutil.rmtree(d)
        os.makedirs(d)
        cmd = [a.symaxis, "map", job["A"], job["B"], "--method", job["method"], "--out", d, "--quiet"] + threads
        t0 = time.monotonic()
        p = run_tool(cmd, a.symaxis)
        seconds = time.monotonic() - t0
        rc = p.returncode
        message = first_error(p) if rc != 0 else None
        json.dump({"seconds": seconds, "message": message}, open(os.path.join(d, "run.json"), "w"))
        with open(code_file, "w") as f:
            f.write("%d\n" % rc)
    row.update({"exit": rc, "message": message, "seconds": seconds, "method_kept": None, "confidence": None,
                "quality": None, "score": None, "verdict": None, "reasons": None,
                "mean": None, "f05": None, "f10": None, "f25": None, "vertex_auc": None, "points": None})
    summary = json.load(open(summary_file)) if os.path.exists(summary_file) else None
    if summary:
        q = summary.get("quality")
        row.update({"method_kept": summary.get("method"), "confidence": summary.get("confidence"), "quality": q})
        if isinstance(q, dict):
            row.update({"score": q.get("score"), "verdict": q.get("verdict"), "reasons": q.get("reasons")})
    if job["gt"] is None or rc != 0 or not os.path.exists(os.path.join(d, "map.txt")):
        return row
    if not (reuse and os.path.exists(os.path.join(ed, "eval.json")) and os.path.exists(os.path.join(ed, "errors.csv"))):
        p = run_tool([a.symaxis, "eval", job["A"], job["B"], os.path.join(d, "map.txt")] + job["gt"] +
                     ["--geodesics", "dijkstra", "--pairs", "400", "--out", ed, "--quiet"] + threads, a.symaxis)
        if p.returncode != 0:
            row["message"] = "eval: " + first_error(p)
            return row
    ev = json.load(open(os.path.join(ed, "eval.json")))
    fb = ev["fraction_below"]
    row.update({"mean": ev["mean"], "f05": fb["0.05"], "f10": fb["0.1"], "f25": fb["0.25"]})
    vq = os.path.join(d, "vertex_quality.txt")
    if os.path.exists(vq):
        q = read_numbers(vq)
        pts = [(q[s], e) for s, e in read_errors(os.path.join(ed, "errors.csv")) if s < len(q)]
        row["points"] = [[round(x, 5), round(e, 5)] for x, e in pts]
        if pts:
            pts = np.array(pts)
            row["vertex_auc"] = auc(1 - pts[:, 0], pts[:, 1] > VERTEX_ERROR)
    return row


def build_jobs(a, methods):
    here = os.path.dirname(os.path.abspath(__file__))
    jobs = []
    lists = [os.path.join(here, "pairs_extended.tsv"), os.path.join(a.baselines, "pairs_nonisometric.tsv")]
    labelled = []
    for f in lists:
        if not os.path.exists(f):
            raise SystemExit("calibrate_quality.py: missing pair list %s" % f)
        labelled += [q for q in read_pairs(f) if q[0] not in {l[0] for l in labelled}]
    known = set()
    for name, src, tgt, kind, f1, f2 in labelled:
        known.add((src, tgt))
        gt = gt_options(kind, f1, f2, a.data, a.out)
        for m in methods:
            jobs.append({"pair": name, "set": "labelled", "source": src, "target": tgt, "method": m,
                         "A": os.path.join(a.data, src), "B": os.path.join(a.data, tgt), "gt": gt})
    if a.check:
        tp = os.path.join(a.data, "tosca_nonisometric", "test_pairs.txt")
        for line in open(tp):
            f = line.split()
            if len(f) < 2:
                continue
            src, tgt = ("tosca_nonisometric/%s.off" % n for n in f[:2])
            if (src, tgt) in known:
                continue
            known.add((src, tgt))
            c1, c2 = ("tosca_nonisometric/corres/%s.vts" % n for n in f[:2])
            name = "tosca_noniso_%s_%s" % (f[0].split("_", 1)[1], f[1].split("_", 1)[1])
            jobs.append({"pair": name, "set": "check", "source": src, "target": tgt, "method": methods[0],
                         "A": os.path.join(a.data, src), "B": os.path.join(a.data, tgt),
                         "gt": gt_options("rows_1based", c1, c2, a.data, a.out)})
    for name, A, B, sl, tl in cannot_match_jobs(a.data, a.out):
        for m in methods:
            jobs.append({"pair": name, "set": "cannot", "source": sl, "target": tl, "method": m,
                         "A": A, "B": B, "gt": None})
    for j in jobs:
        j["dataset"] = dataset_of(j["pair"])
    if a.only:
        jobs = [j for j in jobs if re.search(a.only, j["pair"])]
    return jobs


# ---------------------------------------------------------------------------------------------
# report

def plural(n, word):
    return "%d %s%s" % (n, word, "" if n == 1 else "s")


def fmt(x, f="%.3f"):
    return "–" if x is None or (isinstance(x, float) and x != x) else f % x


def number(v):
    """a number, or the largest of a list of numbers (e.g. one per mesh), else None"""
    if isinstance(v, list):
        v = [x for x in v if isinstance(x, (int, float)) and not isinstance(x, bool)]
        return max(v) if v else None
    return v if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def measure_names(rows):
    """MEASURES, then the other numeric fields of the quality objects (lists: their largest)"""
    names = list(MEASURES)
    for r in rows:
        for k, v in (r["quality"] or {}).items():
            if k not in names and k not in NOT_MEASURES and number(v) is not None:
                names.append(k)
    return names


def qval(r, k):
    if k == "score":
        return r["score"]
    if k == "confidence":
        return r["confidence"]
    return number((r["quality"] or {}).get(k))


def num(x):
    return float("nan") if x is None else float(x)


def told_apart(r):
    """cannot-match row: 'exit 3', 'not mapped', True (doubtful/failed), False (good), None (no verdict)"""
    if r["exit"] == 3:
        return "exit 3"
    if r["exit"] != 0:
        return "not mapped"
    if r["verdict"] is None:
        return None
    return r["verdict"] in ("doubtful", "failed")


def floors(rows, cannot, emit, title):
    """the verdict floors on rows (with ground truth) and cannot (without)"""
    ev = [r for r in rows if r["f25"] is not None]
    emit("**%s** (%s%s)" % (title, plural(len(ev), "evaluated map"),
                            ", " + plural(len(cannot), "cannot-match map") if cannot else ""))
    emit()
    if not ev and not cannot:
        emit("nothing to assess")
        return
    if all(r["verdict"] is None for r in ev + [c for c in cannot if c["exit"] == 0]):
        emit("no verdicts (the program writes no quality object): floors not assessable")
        emit()
        return

    def name(r):
        return "%s/%s (%s, score %s, ≤0.05 %s, ≤0.25 %s)" % (r["pair"], r["method"], r["verdict"], fmt(r["score"]),
                                                          fmt(r["f05"]), fmt(r["f25"]))
    bad = [r for r in ev if r["f25"] < BAD_F25]
    v1 = [r for r in bad if r["verdict"] not in ("doubtful", "failed")]
    good = [r for r in ev if r["f25"] >= GOOD_F25]
    v2 = [r for r in good if r["verdict"] == "failed"]
    exc = [r for r in ev if r["f25"] >= GOOD_F25 and r["f05"] >= EXCELLENT_F05]
    v3 = [r for r in exc if r["verdict"] != "good"]
    share = (len(exc) - len(v3)) / len(exc) if exc else float("nan")
    lines = [("maps under %g within 0.25 are doubtful or failed" % BAD_F25, not v1,
              "%d of %d" % (len(bad) - len(v1), len(bad)), v1),
             ("no map with ≥ %g within 0.25 is failed" % GOOD_F25, not v2, "%d failed of %d" % (len(v2), len(good)), v2),
             ("≥ %g%% of the maps with ≥ %g within 0.25 and ≥ %g within 0.05 are good" %
              (100 * EXCELLENT_SHARE, GOOD_F25, EXCELLENT_F05), not exc or share >= EXCELLENT_SHARE,
              "%d of %d (%s)" % (len(exc) - len(v3), len(exc), fmt(share)), v3)]
    if cannot:
        t = [told_apart(c) for c in cannot]
        v4 = [c for c, x in zip(cannot, t) if x is not True and x != "exit 3"]
        lines.append(("every cannot-match map is doubtful or failed (or exit 3)", not v4,
                      "%d doubtful/failed, %d exit 3, %d other exit, %d good, %d no verdict" %
                      (t.count(True), t.count("exit 3"), t.count("not mapped"), t.count(False), t.count(None)), v4))
    emit("| floor | pass | count |")
    emit("|---|---|---|")
    for text, ok, count, _ in lines:
        emit("| %s | %s | %s |" % (text, "yes" if ok else "**no**", count))
    emit()
    for text, ok, _, viol in lines:
        if viol:
            emit("- violators of \"%s\": %s" % (text, "; ".join(
                name(r) if r["set"] != "cannot" else "%s/%s (exit %d, %s, score %s)" % (
                    r["pair"], r["method"], r["exit"], r["verdict"], fmt(r["score"])) for r in viol)))
    emit()


def threshold_tables(rows, cannot, check, key, emit):
    """verdicts from `key` alone: good if >= t_good, failed if < t_fail"""
    ev = [r for r in rows if r["f25"] is not None and qval(r, key) is not None]
    if not ev:
        return
    bad = [qval(r, key) for r in ev if r["f25"] < BAD_F25]
    good = [qval(r, key) for r in ev if r["f25"] >= GOOD_F25]
    exc = [qval(r, key) for r in ev if r["f25"] >= GOOD_F25 and r["f05"] >= EXCELLENT_F05]
    cm = [qval(c, key) for c in cannot if c["exit"] == 0 and qval(c, key) is not None]
    emit("**Thresholds on %s** (%d labelled maps: %d under %g within 0.25, %d with ≥ %g, %d of them with ≥ %g "
         "within 0.05; %d mapped cannot-match maps). The floors on bad maps, excellent maps and cannot-match maps "
         "depend on t_good alone, the floor on good maps on t_fail alone." %
         (key, len(ev), len(bad), BAD_F25, len(good), GOOD_F25, len(exc), EXCELLENT_F05, len(cm)))
    emit()
    emit("| t_good | bad maps good (must be 0) | excellent maps good (≥ %g) | cannot-match good (must be 0) | all three |"
         % EXCELLENT_SHARE)
    emit("|---|---|---|---|---|")
    ok_good = []
    for t in GRID:
        b = sum(s >= t for s in bad)
        e = sum(s >= t for s in exc) / len(exc) if exc else float("nan")
        c = sum(s >= t for s in cm)
        ok = b == 0 and c == 0 and (not exc or e >= EXCELLENT_SHARE)
        if ok:
            ok_good.append(t)
        emit("| %.2f | %d | %s | %d | %s |" % (t, b, fmt(e), c, "yes" if ok else ""))
    emit()
    emit("| t_fail | good maps failed (must be 0) | bad maps failed | cannot-match failed |")
    emit("|---|---|---|---|")
    ok_fail = []
    for t in GRID:
        g = sum(s < t for s in good)
        if g == 0:
            ok_fail.append(t)
        emit("| %.2f | %d | %d of %d | %d of %d |" % (t, g, sum(s < t for s in bad), len(bad), sum(s < t for s in cm),
                                                      len(cm)))
    emit()
    emit("- t_good meeting its three floors: %s" % (", ".join("%.2f" % t for t in ok_good) or "none on this grid"))
    emit("- t_fail meeting its floor: %s" % (("up to %.2f" % max(ok_fail)) if ok_fail else "none on this grid"))
    if exc and ok_good:
        lo, hi = min(ok_good), max(ok_good)
        t_good = round((lo + hi) / 2 / 0.05) * 0.05 if hi - lo > 0.05 else lo
        t_fail = min(max(ok_fail), t_good) if ok_fail else None
        emit("- e.g. t_good %.2f, t_fail %s" % (t_good, fmt(t_fail, "%.2f")))
        ck = [r for r in check if r["f25"] is not None and qval(r, key) is not None]
        if ck and t_fail is not None:
            cb = [r for r in ck if r["f25"] < BAD_F25 and qval(r, key) >= t_good]
            cg = [r for r in ck if r["f25"] >= GOOD_F25 and qval(r, key) < t_fail]
            ce = [r for r in ck if r["f25"] >= GOOD_F25 and r["f05"] >= EXCELLENT_F05]
            cem = sum(qval(r, key) >= t_good for r in ce)
            emit("- with these on the check set (%d maps): bad maps good %d of %d, good maps failed %d of %d, "
                 "excellent maps good %d of %d" % (len(ck), len(cb), sum(r["f25"] < BAD_F25 for r in ck), len(cg),
                                                   sum(r["f25"] >= GOOD_F25 for r in ck), cem, len(ce)))
    emit()


def report(rows, meta):
    lines = []

    def emit(s=""):
        lines.append(s)

    lab = [r for r in rows if r["set"] == "labelled"]
    chk = [r for r in rows if r["set"] == "check"]
    cm = [r for r in rows if r["set"] == "cannot"]
    default = meta["methods"][0]
    emit("# Calibration of the map-quality estimate")
    emit()
    emit("Maps of `symaxis map` (methods: %s) on pairs_extended.tsv and pairs_nonisometric.tsv (labelled), "
         "%s, and the cannot-match set; errors: `symaxis eval --geodesics dijkstra --pairs 400` "
         "(geodesic error / sqrt(target area)). Written by calibrate_quality.py." %
         (", ".join(meta["methods"]), "the other tosca_nonisometric test pairs (check set, method %s)" % default
          if chk else "no check set"))
    if not meta["has_quality"]:
        emit()
        emit("**The program run writes no quality estimate** (no quality object in summary.json, no "
             "vertex_quality.txt): score, verdict and vertex figures are missing; the old confidence is assessed alone.")
    emit()
    meas = measure_names(rows)

    # per map
    def table(rs, gt=True):
        head = "| pair | method | kept | exit | verdict | score | confidence | " + " | ".join(meas) + " |"
        if gt:
            head += " mean error | ≤ 0.05 | ≤ 0.25 | vertex AUC |"
        head += " seconds | reasons |"
        emit(head)
        emit("|" + "---|" * (head.count("|") - 1))
        for r in rs:
            s = "| %s | %s | %s | %s | %s | %s | %s | " % (r["pair"], r["method"], r["method_kept"] or "–", r["exit"],
                                                         r["verdict"] or "–", fmt(r["score"]), fmt(r["confidence"]))
            s += " | ".join(fmt(qval(r, k)) for k in meas) + " |"
            if gt:
                s += " %s | %s | %s | %s |" % (fmt(r["mean"], "%.4f"), fmt(r["f05"]), fmt(r["f25"]), fmt(r["vertex_auc"]))
            why = "; ".join(r["reasons"] or []) or (r["message"] or "")
            s += " %s | %s |" % (fmt(r["seconds"], "%.1f"), why.replace("|", "/"))
            emit(s)
        emit()

    emit("## Maps")
    emit()
    emit("Labelled maps (%d):" % len(lab))
    emit()
    table(lab)
    if chk:
        emit("Check set (%s):" % plural(len(chk), "map"))
        emit()
        table(chk)
    emit("Cannot-match maps (%d; sources and targets: %s):" % (len(cm), "; ".join(sorted(set(
        "%s → %s" % (r["source"], r["target"]) for r in cm)))))
    emit()
    table(cm, gt=False)

    # 1. Spearman
    emit("## 1. Rank correlation with minus the true mean error")
    emit()
    ev = [r for r in lab if r["mean"] is not None]
    evd = [r for r in ev if r["method"] == default]
    emit("Spearman ρ (ties averaged) over the evaluated labelled maps; positive: higher means better maps "
         "(a measure of badness shows negative). %d maps, %d of method %s; %d labelled maps not evaluated." %
         (len(ev), len(evd), default, len(lab) - len(ev)))
    kept = [r for r in evd if r["method_kept"] and r["method_kept"] != default]
    if kept:
        emit("%d of the %d %s maps kept another method (%s): where it is a requested method too, the map is the same "
             "as that row's (its score may differ by the terms of the requested method)." %
             (len(kept), len(evd), default, ", ".join(sorted(set(r["method_kept"] for r in kept)))))
    if chk:
        emit("Check set: its own column.")
    emit()
    ch = [r for r in chk if r["mean"] is not None]
    emit("| predictor | ρ all maps (n) | ρ %s maps (n) | ρ vs ≤ 0.05, all maps |%s" %
         (default, " ρ check set (n) |" if chk else ""))
    emit("|---|---|---|---|" + ("---|" if chk else ""))
    for k in ["score", "confidence"] + meas:
        r1, n1 = spearman([num(qval(r, k)) for r in ev], [-r["mean"] for r in ev])
        r2, n2 = spearman([num(qval(r, k)) for r in evd], [-r["mean"] for r in evd])
        r3, _ = spearman([num(qval(r, k)) for r in ev], [r["f05"] for r in ev])
        s = "| %s | %s (%d) | %s (%d) | %s |" % (k, fmt(r1), n1, fmt(r2), n2, fmt(r3))
        if chk:
            r4, n4 = spearman([num(qval(r, k)) for r in ch], [-r["mean"] for r in ch])
            s += " %s (%d) |" % (fmt(r4), n4)
        emit(s)
    emit()

    # 2. per vertex
    emit("## 2. Per-vertex quality")
    emit()
    for title, rs in (("labelled", lab), ("check set", chk)):
        rs = [r for r in rs if r["points"]]
        if not rs:
            if title == "labelled":
                emit("no vertex_quality.txt in any labelled map: not assessable")
                emit()
            continue
        pts = np.array([p for r in rs for p in r["points"]], float)
        pooled = auc(1 - pts[:, 0], pts[:, 1] > VERTEX_ERROR)
        per = [r["vertex_auc"] for r in rs if r["vertex_auc"] is not None and r["vertex_auc"] == r["vertex_auc"]]
        wrong = float((pts[:, 1] > VERTEX_ERROR).mean())
        emit("%s: AUC of 1 - vertex quality for the ground-truth points with error > %g: pooled %s (%d points of "
             "%s, %.1f%% of them wrong); per map median %s (%s with both classes; quartiles %s, %s)" %
             (title, VERTEX_ERROR, fmt(pooled), len(pts), plural(len(rs), "map"), 100 * wrong,
              fmt(float(np.median(per)) if per else None), plural(len(per), "map"),
              fmt(float(np.percentile(per, 25)) if per else None), fmt(float(np.percentile(per, 75)) if per else None)))
        emit()

    # 3. floors
    emit("## 3. Verdict floors (the verdicts of the program)")
    emit()
    floors(lab, cm, emit, "labelled maps and cannot-match maps")
    if chk:
        floors(chk, [], emit, "check set")

    # 4. thresholds
    emit("## 4. Threshold suggestion")
    emit()
    for key in ("score", "confidence"):
        threshold_tables(lab, cm, chk, key, emit)
    emit("**Each measure alone**: map-level AUC for telling the good maps (≥ %g within 0.25) from the bad ones "
         "(under %g within 0.25, and the mapped cannot-match maps), with the measure's direction, and the "
         "interval of thresholds that separates them without error, if any." % (GOOD_F25, BAD_F25))
    emit()
    emit("| measure | good maps | bad maps | AUC | direction | separating interval |")
    emit("|---|---|---|---|---|---|")
    evl = [r for r in lab if r["f25"] is not None]
    for k in ["score", "confidence"] + meas:
        g = [num(qval(r, k)) for r in evl if r["f25"] >= GOOD_F25]
        b = [num(qval(r, k)) for r in evl if r["f25"] < BAD_F25] + \
            [num(qval(c, k)) for c in cm if c["exit"] == 0]
        g = [x for x in g if x == x]
        b = [x for x in b if x == x]
        if not g or not b:
            emit("| %s | %d | %d | – | – | – |" % (k, len(g), len(b)))
            continue
        A = auc(g + b, [True] * len(g) + [False] * len(b))
        if A >= 0.5:
            direction, sep = "higher is better", ("(%s, %s]" % (fmt(max(b), "%.4g"), fmt(min(g), "%.4g"))
                                                  if min(g) > max(b) else "none")
        else:
            direction, sep = "lower is better", ("[%s, %s)" % (fmt(max(g), "%.4g"), fmt(min(b), "%.4g"))
                                                 if max(g) < min(b) else "none")
        emit("| %s | %d | %d | %s | %s | %s |" % (k, len(g), len(b), fmt(max(A, 1 - A)), direction, sep))
    emit()
    secs = [r["seconds"] for r in rows if r["seconds"] is not None]
    qs = [x for x in ((r["quality"] or {}).get("seconds") for r in rows) if isinstance(x, (int, float))]
    emit("Map wall time: median %s s, total %s s over %d maps%s." %
         (fmt(float(np.median(secs)) if secs else None, "%.1f"), fmt(float(sum(secs)) if secs else None, "%.0f"),
          len(secs), "; quality estimate: median %s s" % fmt(float(np.median(qs)), "%.2f") if qs else ""))
    return "\n".join(lines) + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.normpath(os.path.join(here, "..", "..", ".."))
    ap = argparse.ArgumentParser(description="calibrate the map-quality estimate of symaxis map")
    ap.add_argument("symaxis")
    ap.add_argument("--out", default="quality_calibration")
    ap.add_argument("--data", default=os.environ.get("SYMAXIS_DATA_DIR", os.path.join(repo, "..", "shared", "data")))
    ap.add_argument("--baselines", default=os.path.join(repo, "..", "shared", "baselines"))
    ap.add_argument("--methods", default="symaxis,bim", help="comma-separated --method values (first: the default)")
    ap.add_argument("--check", action="store_true", help="also the other tosca_nonisometric test pairs")
    ap.add_argument("--only", default=None, help="keep the pairs whose name matches this regular expression")
    ap.add_argument("--jobs", type=int, default=1, help="maps run at once (each with --threads 1 when above 1)")
    ap.add_argument("--resume", action="store_true", help="keep the maps and evaluations of an earlier run into OUT")
    ap.add_argument("--replot", action="store_true", help="run nothing: the report again from OUT/results.json")
    ap.add_argument("--results", default=None, help="copy report.md into this folder")
    a = ap.parse_args()
    a.out = os.path.abspath(a.out)
    a.data = os.path.normpath(a.data)
    os.makedirs(a.out, exist_ok=True)
    results_file = os.path.join(a.out, "results.json")
    if a.replot:
        saved = json.load(open(results_file))
        rows, meta = saved["rows"], saved["meta"]
    else:
        if not os.path.isdir(a.data):
            raise SystemExit("calibrate_quality.py: no data folder %s" % a.data)
        methods = [m for m in a.methods.split(",") if m]
        help_map = subprocess.run([a.symaxis, "help", "map"], capture_output=True, text=True)
        help_text = help_map.stdout + help_map.stderr
        has_quality = "vertex_quality.txt" in help_text
        threads = ["--threads", "1"] if a.jobs > 1 and "--threads" in help_text else []
        jobs = build_jobs(a, methods)
        print("%d maps (%s); the program %s quality estimate" %
              (len(jobs), ", ".join("%d %s" % (sum(j["set"] == s for j in jobs), s) for s in ("labelled", "check", "cannot")),
               "writes a" if has_quality else "writes no"), file=sys.stderr)
        sys.stderr.flush()
        rows = [None] * len(jobs)
        t0 = time.monotonic()

        def one(k):
            r = run_job(jobs[k], a, threads, has_quality)
            rows[k] = r
            print("[%d/%d %.0fs] %s %s: exit %d, kept %s, verdict %s, score %s, confidence %s, mean %s, ≤0.25 %s%s" %
                  (sum(x is not None for x in rows), len(jobs), time.monotonic() - t0, r["pair"], r["method"],
                   r["exit"], r["method_kept"], r["verdict"], fmt(r["score"]), fmt(r["confidence"]),
                   fmt(r["mean"], "%.4f"), fmt(r["f25"]), (" (" + r["message"] + ")") if r["message"] else ""),
                  file=sys.stderr)
            sys.stderr.flush()

        if a.jobs > 1:
            with ThreadPoolExecutor(max_workers=a.jobs) as pool:
                list(pool.map(one, range(len(jobs))))
        else:
            for k in range(len(jobs)):
                one(k)
        meta = {"methods": methods, "has_quality": has_quality or any(r["quality"] for r in rows),
                "check": a.check, "only": a.only}
        with open(results_file + ".tmp", "w") as f:
            json.dump({"meta": meta, "rows": rows}, f, indent=0)
        os.replace(results_file + ".tmp", results_file)
    text = report(rows, meta)
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write(text)
    print(text)
    if a.results:
        os.makedirs(a.results, exist_ok=True)
        shutil.copy(os.path.join(a.out, "report.md"), os.path.join(a.results, "report.md"))
    print("wrote %s and %s" % (results_file, os.path.join(a.out, "report.md")), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
