#!/usr/bin/env python3
"""Throughput on a collection: every ordered pair of the 10 SCAPE meshes (90 maps).

(a) one `symaxis map A B --threads 1` process per pair, W at a time;
(b) one `symaxis batch LIST --pairs all --jobs W --cache C` (each mesh analysed once) with an
    empty cache folder C (cold);
(c) the same into a fresh output folder with the cache that (b) filled (warm);
each with W = 1 and W = 2 workers, in one run. Reports the wall time, the pairs per minute, the
peak resident memory (per process for (a), of the one batch process for (b) and (c)) and the
speed-up over (a) with the same workers, and checks that every map.txt of (b) and (c) is
byte-identical to (a)'s. Then, per mesh, the time to analyse it and save the analysis against the
time to load it (`symaxis analyze MESH --cache C --threads 1`, cold then warm), and the size of
the saved analysis.

usage: run_collections.py SYMAXIS [--data DIR] [--out DIR] [--workers 1,2] [--repeat N] [--analyses-only]
The data folder is ../shared/data (or $SYMAXIS_DATA_DIR); without it the benchmark is skipped.
"""
import argparse
import concurrent.futures
import filecmp
import os
import shutil
import statistics
import subprocess
import sys
import time


def timed(cmd):
    """wall seconds and peak resident MB of one process (GNU time)"""
    t0 = time.monotonic()
    p = subprocess.run(["/usr/bin/time", "-f", "%M"] + cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                       text=True)
    seconds = time.monotonic() - t0
    lines = [l for l in p.stderr.strip().splitlines() if l.strip()]
    peak = int(lines[-1]) / 1024.0 if lines and lines[-1].strip().isdigit() else float("nan")
    return p.returncode, seconds, peak


def separate_maps(symaxis, meshes, out, workers):
    pairs = [(a, b) for a in meshes for b in meshes if a != b]
    def one(ab):
        a, b = ab
        d = os.path.join(out, stem(a) + "_to_" + stem(b))
        return timed([symaxis, "map", a, b, "--threads", "1", "--quiet", "-o", d])
    t0 = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:
        results = list(pool.map(one, pairs))
    wall = time.monotonic() - t0
    failed = sum(1 for r in results if r[0] != 0)
    return wall, max(r[2] for r in results), failed, len(pairs)


def batch(symaxis, meshes, out, workers, cache):
    os.makedirs(out, exist_ok=True)
    lst = os.path.join(out, "meshes.txt")
    with open(lst, "w") as f:
        f.write("\n".join(meshes) + "\n")
    rc, wall, peak = timed([symaxis, "batch", lst, "--pairs", "all", "--jobs", str(workers), "--quiet", "-o", out,
                            "--cache", cache])
    failed = 0
    with open(os.path.join(out, "batch.csv")) as f:
        failed = sum(1 for line in f.readlines()[1:] if ",failed," in line)
    return wall, peak, failed, len(meshes) * (len(meshes) - 1)


def analysis_times(symaxis, meshes, cache, repeat):
    """per mesh: median seconds to analyse and save (the entry removed before each run), median
    seconds to load, bytes of the file"""
    def run(m):
        p = subprocess.run([symaxis, "analyze", m, "--cache", cache, "--threads", "1"], stdout=subprocess.PIPE,
                           text=True)
        return float(p.stdout.split(" in ")[1].split(" s")[0])
    out = []
    for m in meshes:
        entry = lambda: [f for f in os.listdir(cache) if f.startswith(stem(m) + "-")] if os.path.isdir(cache) else []
        make = []
        for _ in range(repeat):
            for f in entry():
                os.remove(os.path.join(cache, f))
            make.append(run(m))
        load = [run(m) for _ in range(repeat)]
        out.append((stem(m), statistics.median(make), statistics.median(load),
                    os.path.getsize(os.path.join(cache, entry()[0]))))
    return out


def stem(path):
    return os.path.splitext(os.path.basename(path))[0]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.abspath(os.path.join(here, "..", "..", ".."))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("symaxis")
    ap.add_argument("--data", default=os.environ.get("SYMAXIS_DATA_DIR", os.path.join(repo, "..", "shared", "data")))
    ap.add_argument("--out", default=os.path.join(here, "results"))
    ap.add_argument("--work", default=None, help="folder of the maps (default: OUT/maps)")
    ap.add_argument("--workers", default="1,2")
    ap.add_argument("--repeat", type=int, default=1, help="runs of each configuration (the median is reported)")
    ap.add_argument("--analyses-only", action="store_true",
                    help="only the per-mesh times to analyse and to load, written to OUT/analyses.md")
    a = ap.parse_args()
    folder = os.path.join(a.data, "klf11", "SCAPE", "Meshes")
    meshes = [os.path.join(folder, "mesh%03d.off" % k) for k in range(10)]
    if not all(os.path.exists(m) for m in meshes):
        print("skipped: the SCAPE meshes are not in %s (set --data or SYMAXIS_DATA_DIR)" % folder)
        return 0
    work = a.work or os.path.join(a.out, "maps")
    rows, mismatches = [], []
    modes = (("separate", "90 separate `symaxis map`"), ("cold", "`symaxis batch --cache`, cold cache"),
             ("warm", "`symaxis batch --cache`, warm cache"))
    for w in ([] if a.analyses_only else [int(x) for x in a.workers.split(",")]):
        figures = {}
        for mode, _ in modes:
            walls, peaks, fails = [], [], 0
            for r in range(a.repeat):
                d = os.path.join(work, "%s_%d_%d" % (mode, w, r))
                cache = os.path.join(work, "cache_%d_%d" % (w, r))
                shutil.rmtree(d, ignore_errors=True)
                if mode == "cold":
                    shutil.rmtree(cache, ignore_errors=True)
                if mode == "separate":
                    wall, peak, failed, n = separate_maps(a.symaxis, meshes, d, w)
                else:
                    wall, peak, failed, n = batch(a.symaxis, meshes, d, w, cache)
                walls.append(wall)
                peaks.append(peak)
                fails += failed
                print("%-8s workers %d run %d: %.1f s, peak %.0f MB, %d failed" % (mode, w, r, wall, peak, failed),
                      flush=True)
            figures[mode] = (statistics.median(walls), max(peaks), fails, n)
        # the maps of the batches against the separate calls'
        for mode in ("cold", "warm"):
            for x in meshes:
                for y in meshes:
                    name = stem(x) + "_to_" + stem(y)
                    f1 = os.path.join(work, "separate_%d_0" % w, name, "map.txt")
                    f2 = os.path.join(work, "%s_%d_0" % (mode, w), name, "map.txt")
                    if x != y and os.path.exists(f1) != os.path.exists(f2) or \
                            (os.path.exists(f1) and not filecmp.cmp(f1, f2, shallow=False)):
                        mismatches.append("%s (%s, workers %d)" % (name, mode, w))
        for mode, title in modes:
            wall, peak, fails, n = figures[mode]
            rows.append((title, w, wall, 60.0 * n / wall, peak, figures["separate"][0] / wall, fails))
    cache = os.path.join(work, "cache_analyze")
    shutil.rmtree(cache, ignore_errors=True)
    times = analysis_times(a.symaxis, meshes, cache, a.repeat)
    os.makedirs(a.out, exist_ok=True)
    lines = ["# Collections: the 90 ordered pairs of the 10 SCAPE meshes", "",
             "Written by run_collections.py (%d run(s) of each configuration, median wall time)." % a.repeat, ""] + ([
             "The pairs were not mapped (--analyses-only).", ""] if a.analyses_only else [
             "| mode | workers | wall s | pairs / min | peak MB (a process) | speed-up over separate | failed |",
             "|---|---|---|---|---|---|---|"])
    for title, w, wall, ppm, peak, ratio, fails in rows:
        lines.append("| %s | %d | %.1f | %.1f | %.0f | %.2f | %d |" % (title, w, wall, ppm, peak, ratio, fails))
    if not a.analyses_only:
        lines += ["", "Maps of the batches byte-identical to the separate calls' (map.txt, every pair mapped): %s." %
                  ("yes" if not mismatches else "no: " + ", ".join(mismatches))]
    lines += ["", "Per mesh (`symaxis analyze MESH --cache C --threads 1`, cold then warm, median of %d):" % a.repeat, "",
              "| mesh | analyse and save s | load s | load / analyse | file MB |", "|---|---|---|---|---|"]
    for name, t_make, t_load, size in times:
        lines.append("| %s | %.2f | %.3f | %.1f%% | %.1f |" % (name, t_make, t_load, 100 * t_load / t_make, size / 1e6))
    med = lambda k: statistics.median(t[k] for t in times)
    lines.append("| median | %.2f | %.3f | %.1f%% | %.1f |" % (med(1), med(2), 100 * med(2) / med(1), med(3) / 1e6))
    # the full run's table is kept when only the analyses are timed
    open(os.path.join(a.out, "analyses.md" if a.analyses_only else "collections.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 1 if mismatches else 0


if __name__ == "__main__":
    sys.exit(main())
