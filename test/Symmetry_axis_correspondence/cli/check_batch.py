#!/usr/bin/env python3
"""`symaxis batch` as a user drives it: batch.csv read with the csv module and numpy, field by
field; the maps byte-identical to `symaxis map`'s and whatever the number of jobs; a failed mesh
that fails its pairs only (exit code 8); a second run that keeps the complete pairs; a run killed
with SIGKILL and started again that completes with the same maps; saved analyses (--cache): the
same maps from a cold and a warm cache, and a truncated, corrupted, other-version, foreign, stale
or alien cache file reported in one line and replaced; the batch as command lines (--emit-jobs)
run by GNU parallel, with the same table and maps; the command-line errors.

usage: check_batch.py SYMAXIS CGAL_DATA_ARCHIVE WORK_DIR
(the meshes: CGAL's camel and cow from Debian's libcgal-demo archive, a rotated and scaled copy
of the camel written here, and a file that is no mesh)
"""
import csv
import filecmp
import math
import os
import shutil
import signal
import subprocess
import sys
import tarfile
import time

import numpy as np

VERTICES = "1500"
COLUMNS = ["pair", "source", "target", "status", "exit_code", "error", "method", "confidence", "verdict", "score",
           "distortion", "coverage", "seconds", "reused"]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)


def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    v = np.array(words[4:4 + 3 * nv], float).reshape(nv, 3)
    f = np.array(words[4 + 3 * nv:4 + 3 * nv + 4 * nf], int).reshape(nf, 4)
    return v, f


def write_moved_copy(src, dst):
    """a rotated, scaled and shifted copy: a pair with the identity as its map"""
    v, f = read_off(src)
    c, s = math.cos(0.7), math.sin(0.7)
    r = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    v = 1.5 * v @ r.T + np.array([3.0, -1.0, 2.0])
    with open(dst, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(v), len(f)))
        out.writelines("%.17g %.17g %.17g\n" % tuple(p) for p in v)
        out.writelines("%d %d %d %d\n" % tuple(x) for x in f)


def extract_meshes(archive, work):
    """CGAL's camel and cow from the archive, and the moved camel, in WORK (emptied): their paths"""
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    with tarfile.open(archive) as t:
        for m in ("data/meshes/camel.off", "data/meshes/cow.off"):
            t.extract(m, work)
    camel, cow = (os.path.join(work, "data", "meshes", m) for m in ("camel.off", "cow.off"))
    moved = os.path.join(work, "moved_camel.off")
    write_moved_copy(camel, moved)
    return camel, cow, moved


def run(cmd, **kw):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def read_table(folder):
    with open(os.path.join(folder, "batch.csv"), newline="") as f:
        rows = list(csv.reader(f))
    check(rows and rows[0] == COLUMNS, "batch.csv header %s" % (rows[0] if rows else None))
    return [dict(zip(rows[0], r)) for r in rows[1:]]


def check_map_file(path, n_source, target_vertices, target_faces):
    m = np.loadtxt(path, ndmin=2)
    check(m.shape == (n_source, 5), "%s: shape %s, expected (%d, 5)" % (path, m.shape, n_source))
    if m.shape[1] == 5:
        check((m[:, 0] >= 0).all() and (m[:, 0] < target_vertices).all() and (m[:, 0] == np.round(m[:, 0])).all(),
              "%s: a target vertex out of range" % path)
        check((m[:, 1] >= 0).all() and (m[:, 1] < target_faces).all(), "%s: a face out of range" % path)
        w = m[:, 2:]
        check((w >= -1e-9).all() and (np.abs(w.sum(1) - 1) < 1e-6).all(), "%s: barycentric weights" % path)


def check_rows(rows, expected_pairs, meshes, bad):
    check([r["pair"] for r in rows] == expected_pairs, "pairs of batch.csv: %s" % [r["pair"] for r in rows])
    for r in rows:
        src, tgt = r["source"], r["target"]
        if bad in (src, tgt):
            check(r["status"] == "failed" and r["exit_code"] == "2" and os.path.basename(bad) in r["error"],
                  "%s: a pair with the broken file is failed with exit code 2 and names it: %s" % (r["pair"], r))
            continue
        check(r["status"] == "ok" and r["exit_code"] == "0" and r["error"] == "", "%s: ok row %s" % (r["pair"], r))
        check(r["method"] in ("symaxis", "bim"), "%s: method %s" % (r["pair"], r["method"]))
        check(r["verdict"] in ("good", "doubtful", "failed"), "%s: verdict %s" % (r["pair"], r["verdict"]))
        for k in ("confidence", "score", "coverage"):
            check(0 <= float(r[k]) <= 1, "%s: %s = %s out of [0, 1]" % (r["pair"], k, r[k]))
        check(float(r["distortion"]) >= 0 and float(r["seconds"]) >= 0 and r["reused"] in ("0", "1"),
              "%s: distortion, seconds, reused %s" % (r["pair"], r))
        vs, _ = meshes[src]
        vt, ft = meshes[tgt]
        check_map_file(r["_map"], len(vs), len(vt), len(ft))


def main():
    symaxis, archive, work = sys.argv[1:4]
    if not os.path.exists(archive):
        print("skipped: no %s (Debian's libcgal-demo)" % archive)
        return 0
    camel, cow, moved = extract_meshes(archive, work)
    bad = os.path.join(work, "broken.off")
    open(bad, "w").write("OFF\n3 1 0\n0 0 0\n1 0 0\n")  # cut short
    good = [camel, cow, moved]
    meshes = {m: read_off(m) for m in good}
    names = {m: os.path.splitext(os.path.basename(m))[0] for m in good + [bad]}
    opts = ["--vertices", VERTICES, "--quiet"]

    # every ordered pair of four meshes, one of them broken, on two jobs
    with open(os.path.join(work, "list.txt"), "w") as f:
        f.write("# the meshes\n%s\n%s\n\n%s\n%s\n" % (camel, cow, moved, bad))
    everything = good + [bad]
    all_pairs = ["%s_to_%s" % (names[a], names[b]) for a in everything for b in everything if a != b]
    run1 = os.path.join(work, "run1")
    p = run([symaxis, "batch", os.path.join(work, "list.txt"), "-o", run1, "--jobs", "2"] + opts)
    check(p.returncode == 8, "a batch with failed pairs exits with 8, got %d: %s" % (p.returncode, p.stderr))
    rows = read_table(run1)
    for r in rows:
        r["_map"] = os.path.join(run1, r["pair"], "map.txt")
    check_rows(rows, all_pairs, meshes, bad)
    check(all(r["reused"] == "0" for r in rows), "a first run reuses nothing")

    # the same maps as symaxis map, and with one job from a pair table (named by name and by path)
    single = os.path.join(work, "single")
    p = run([symaxis, "map", camel, cow, "-o", single] + opts)
    check(p.returncode == 0, "symaxis map camel cow: %s" % p.stderr)
    check(filecmp.cmp(os.path.join(single, "map.txt"), os.path.join(run1, "camel_to_cow", "map.txt"), shallow=False),
          "the batch's camel_to_cow/map.txt is byte-identical to symaxis map's")
    with open(os.path.join(work, "pairs.tsv"), "w") as f:
        f.write("# pair\tsource\ttarget\tnote\nx\tcow\t%s\tby name and by path\ny\tmoved_camel.off\tcamel\t-\n" % camel)
    run2 = os.path.join(work, "run2")
    p = run([symaxis, "batch", os.path.join(work, "list.txt"), "-o", run2, "--jobs", "1",
             "--pairs", "file:" + os.path.join(work, "pairs.tsv")] + opts)
    check(p.returncode == 0, "a batch of good pairs exits with 0, got %d: %s" % (p.returncode, p.stderr))
    rows2 = read_table(run2)
    check([r["pair"] for r in rows2] == ["cow_to_camel", "moved_camel_to_camel"], "pairs of the table: %s" % rows2)
    for r in rows2:
        for name in ("map.txt", "p2p.txt", "vertex_quality.txt"):
            check(filecmp.cmp(os.path.join(run1, r["pair"], name), os.path.join(run2, r["pair"], name), shallow=False),
                  "%s/%s is the same with 1 job and with 2" % (r["pair"], name))
    # the moved copy maps to the camel nearly by the identity
    m = np.loadtxt(os.path.join(run2, "moved_camel_to_camel", "p2p.txt"), ndmin=1).astype(int)
    v, _ = meshes[camel]
    extent = np.linalg.norm(v.max(0) - v.min(0))
    check(np.median(np.linalg.norm(v[m] - v, axis=1)) < 0.05 * extent, "moved camel -> camel is near the identity")

    # a template: every mesh to the cow
    run4 = os.path.join(work, "run4")
    p = run([symaxis, "batch", os.path.join(work, "list.txt"), "-o", run4, "--pairs", "template:cow"] + opts)
    check(p.returncode == 8 and [r["pair"] for r in read_table(run4)] ==
          ["camel_to_cow", "moved_camel_to_cow", "broken_to_cow"], "template:cow: %d %s" % (p.returncode, p.stderr))

    # a second run keeps the complete pairs and maps the failed ones again
    before = {r["pair"]: os.stat(os.path.join(run1, r["pair"], "map.txt")).st_mtime_ns
              for r in rows if r["status"] == "ok"}
    p = run([symaxis, "batch", os.path.join(work, "list.txt"), "-o", run1, "--jobs", "2"] + opts)
    rows = read_table(run1)
    check(p.returncode == 8, "the second run still has the failed pairs")
    for r in rows:
        if r["pair"] in before:
            check(r["reused"] == "1" and float(r["seconds"]) == 0, "%s is kept: %s" % (r["pair"], r))
            check(os.stat(os.path.join(run1, r["pair"], "map.txt")).st_mtime_ns == before[r["pair"]],
                  "%s/map.txt is not written again" % r["pair"])
        else:
            check(r["reused"] == "0" and r["status"] == "failed", "%s is tried again: %s" % (r["pair"], r))

    # SIGKILL after the first complete pair, then a run that completes the rest with the same maps
    with open(os.path.join(work, "good.txt"), "w") as f:
        f.write("\n".join(good) + "\n")
    run3 = os.path.join(work, "run3")
    proc = subprocess.Popen([symaxis, "batch", os.path.join(work, "good.txt"), "-o", run3, "--jobs", "1"] + opts,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and proc.poll() is None:
        done = [d for d in os.listdir(run3) if os.path.exists(os.path.join(run3, d, "summary.json"))] \
            if os.path.isdir(run3) else []
        if done:
            break
        time.sleep(0.05)
    killed = proc.poll() is None
    if killed:
        proc.send_signal(signal.SIGKILL)
    proc.wait()
    check(killed, "the batch was still running after its first pair (it could not be killed halfway)")
    complete = [d for d in os.listdir(run3) if os.path.exists(os.path.join(run3, d, "summary.json"))]
    check(len(complete) < 6, "killed halfway: %d of 6 pairs complete" % len(complete))
    p = run([symaxis, "batch", os.path.join(work, "good.txt"), "-o", run3, "--jobs", "2"] + opts)
    check(p.returncode == 0, "the run after the kill exits with 0: %s" % p.stderr)
    rows3 = read_table(run3)
    check(sum(r["reused"] == "1" for r in rows3) == len(complete), "the pairs complete before the kill are kept")
    for r in rows3:
        for name in ("map.txt", "p2p.txt", "vertex_quality.txt", "map.ply"):
            check(filecmp.cmp(os.path.join(run1, r["pair"], name), os.path.join(run3, r["pair"], name), shallow=False),
                  "%s/%s after the kill is the uninterrupted run's" % (r["pair"], name))

    # saved analyses: a cold cache, a warm one, and every kind of bad cache file replaced
    cache = os.path.join(work, "cache")
    cold, warm = os.path.join(work, "cold"), os.path.join(work, "warm")
    p = run([symaxis, "map", camel, cow, "--cache", cache, "-o", cold] + opts)
    check(p.returncode == 0 and "cache:" not in p.stderr, "map --cache, cold: %d %s" % (p.returncode, p.stderr))
    files = sorted(os.listdir(cache))
    check(len(files) == 2 and files[0].startswith("camel-") and files[1].startswith("cow-") and
          all(f.endswith(".analysis") for f in files), "the cache holds one file per input: %s" % files)
    p = run([symaxis, "map", camel, cow, "--cache", cache, "-o", warm] + opts)
    check(p.returncode == 0 and p.stderr == "", "map --cache, warm: %d %s" % (p.returncode, p.stderr))
    for d in (cold, warm):
        check(filecmp.cmp(os.path.join(single, "map.txt"), os.path.join(d, "map.txt"), shallow=False),
              "the map from %s analyses is byte-identical to the map from the meshes" % os.path.basename(d))
    camel_file = os.path.join(cache, files[0])
    good_bytes = open(camel_file, "rb").read()
    other = os.path.join(work, "cache_other")
    run([symaxis, "analyze", camel, "--cache", other, "--vertices", "1000", "--quiet"])
    stale_bytes = open(os.path.join(other, os.listdir(other)[0]), "rb").read()
    foreign_bytes = open(os.path.join(cache, files[1]), "rb").read()
    damages = {
        "truncated": good_bytes[:len(good_bytes) // 2],
        "corrupted": good_bytes[:len(good_bytes) // 3] + bytes([good_bytes[len(good_bytes) // 3] ^ 1]) +
                     good_bytes[len(good_bytes) // 3 + 1:],
        "other_version": good_bytes[:16] + b"\x09" + good_bytes[17:],
        "not_an_analysis": b"OFF\n",
        "other_parameters": stale_bytes,
        "other_input": foreign_bytes,
    }
    for problem, data in damages.items():
        open(camel_file, "wb").write(data)
        d = os.path.join(work, "damaged_" + problem)
        p = run([symaxis, "map", camel, cow, "--cache", cache, "-o", d] + opts)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        check(p.returncode == 0 and len(lines) == 1 and "cache:" in lines[0] and "(%s)" % problem in lines[0],
              "a %s cache file is reported in one line: %d %s" % (problem, p.returncode, p.stderr))
        check(filecmp.cmp(os.path.join(single, "map.txt"), os.path.join(d, "map.txt"), shallow=False),
              "the map after a %s cache file is the map from the meshes" % problem)
        p = run([symaxis, "map", camel, cow, "--cache", cache, "-o", d + "_again"] + opts)
        check(p.returncode == 0 and p.stderr == "", "the %s cache file is replaced by a valid one: %s" %
              (problem, p.stderr))
    check(not [f for f in os.listdir(cache) if f.startswith(".partial-")], "no temporary file left in the cache")
    run5 = os.path.join(work, "run5")
    p = run([symaxis, "batch", os.path.join(work, "good.txt"), "-o", run5, "--cache", cache, "--jobs", "2"] + opts)
    check(p.returncode == 0, "batch --cache: %d %s" % (p.returncode, p.stderr))
    for r in read_table(run5):
        check(filecmp.cmp(os.path.join(run1, r["pair"], "map.txt"), os.path.join(run5, r["pair"], "map.txt"),
                          shallow=False), "%s from cached analyses is the batch's map" % r["pair"])

    # the batch as command lines, run by GNU parallel: the same table and maps
    if shutil.which("parallel"):
        jobs, run6 = os.path.join(work, "jobs"), os.path.join(work, "run6")
        p = run([symaxis, "batch", os.path.join(work, "good.txt"), "-o", run6, "--cache",
                 os.path.join(work, "cache_jobs"), "--emit-jobs", jobs] + opts)
        check(p.returncode == 0, "batch --emit-jobs: %d %s" % (p.returncode, p.stderr))
        counts = [sum(1 for _ in open(os.path.join(jobs, f))) for f in ("analyses.txt", "pairs.txt", "table.txt")]
        check(counts == [3, 6, 1], "emitted lines (analyses, pairs, table): %s" % counts)
        for phase in ("analyses", "pairs"):
            p = run(["parallel", "--will-cite", "--jobs", "2", "--halt", "never", "--joblog",
                     os.path.join(jobs, phase + ".log")], stdin=open(os.path.join(jobs, phase + ".txt")))
            check(p.returncode == 0, "parallel < %s.txt: %d %s" % (phase, p.returncode, p.stderr))
        p = run(["bash", os.path.join(jobs, "table.txt")])
        check(p.returncode == 0, "the table job: %d %s" % (p.returncode, p.stderr))
        strip = lambda rows: [{k: v for k, v in r.items() if k not in ("seconds", "reused")} for r in rows]
        rows6 = read_table(run6)
        check(strip(rows6) == strip(read_table(run3)), "the table of the emitted jobs is the batch's (timings aside)")
        check(all(r["reused"] == "1" for r in rows6), "the table job maps nothing again")
        for r in rows6:
            check(filecmp.cmp(os.path.join(run1, r["pair"], "map.txt"), os.path.join(run6, r["pair"], "map.txt"),
                              shallow=False), "%s by GNU parallel is the batch's map" % r["pair"])
    else:
        print("skipped part: GNU parallel is not installed (Debian's parallel)")

    # command-line and list errors
    list_path = os.path.join(work, "list.txt")
    for args, code, what in (
            (["--pairs", "some"], 1, "an unknown --pairs"),
            (["--pairs", "template:horse"], 1, "a template not in the list"),
            (["--jobs", "0"], 1, "--jobs 0")):
        p = run([symaxis, "batch", list_path, "-o", os.path.join(work, "errors")] + args + opts)
        check(p.returncode == code and p.stderr.strip(), "%s exits with %d: %d %s" % (what, code, p.returncode,
                                                                                       p.stderr))
    with open(os.path.join(work, "twice.txt"), "w") as f:
        f.write("%s\n%s\n" % (camel, os.path.join(work, "data", "..", "data", "meshes", "camel.off")))
    with open(os.path.join(work, "unknown.tsv"), "w") as f:
        f.write("camel\thorse\n")
    for args, what, word in (
            ([os.path.join(work, "twice.txt")], "two meshes of one name", "line 2"),
            ([os.path.join(work, "good.txt"), "--pairs", "file:" + os.path.join(work, "unknown.tsv")],
             "a pair of an unknown mesh", "horse"),
            ([os.path.join(work, "none.txt")], "a missing list", "none.txt")):
        p = run([symaxis, "batch"] + args + ["-o", os.path.join(work, "errors")] + opts)
        check(p.returncode == 2 and word in p.stderr, "%s exits with 2 and says '%s': %d %s" % (what, word,
                                                                                            p.returncode, p.stderr))
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("symaxis batch: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
