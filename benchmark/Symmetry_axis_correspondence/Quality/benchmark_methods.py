#!/usr/bin/env python3
"""The methods of `symaxis map` on the benchmark pairs, next to the original BIM program.

For every pair of ../shared/baselines/pairs.tsv and every method (default: the symmetry-axis
method, then the BIM mode, in the same run): `symaxis map A B --method M` RUNS times under
/usr/bin/time (median wall time and peak memory, median time of each step from summary.json),
then `symaxis eval` with the benchmark's metric (edge-graph Dijkstra, the 400 evenly chosen
ground-truth pairs). Prints a markdown table with the original program's figures beside ours.

usage: benchmark_methods.py SYMAXIS [--methods symaxis,bim] [--data DIR] [--baselines DIR]
                            [--runs N] [--out DIR]
"""
import argparse, json, os, re, statistics, subprocess, sys, tempfile

def baseline_table(readme):
    rows = {}
    for line in open(readme):
        m = re.match(r"\|\s*(\w+)\s*\|\s*([\d.]+)\s*\|\s*([\d.]+)\s*\|\s*([\d.]+)\s*\|\s*(\d+)\s*\|\s*(\d+)\s*\|", line)
        if m:
            rows[m.group(1)] = tuple(float(x) for x in m.groups()[1:])
    return rows

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.normpath(os.path.join(here, "..", "..", ".."))
    ap = argparse.ArgumentParser()
    ap.add_argument("symaxis")
    ap.add_argument("--data", default=os.environ.get("SYMAXIS_DATA_DIR", os.path.join(repo, "..", "shared", "data")))
    ap.add_argument("--baselines", default=os.path.join(repo, "..", "shared", "baselines"))
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--methods", default="symaxis,bim")
    ap.add_argument("--out", default=tempfile.mkdtemp(prefix="symaxis_bim_"))
    a = ap.parse_args()
    pairs_file = os.path.join(a.baselines, "pairs.tsv")
    if not os.path.exists(pairs_file) or not os.path.isdir(a.data):
        print("benchmark_methods.py: no benchmark data (%s, %s): nothing to do" % (pairs_file, a.data))
        return 0
    base = baseline_table(os.path.join(a.baselines, "README.md"))
    print("| pair | method | ≤ 0.05 (BIM) | ≤ 0.25 (BIM) | mean (BIM) | seconds (BIM) | ratio | peak MB (BIM) | steps (median s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    jobs = []
    for line in open(pairs_file):
        if line.startswith("#") or not line.strip():
            continue
        for method in a.methods.split(","):
            jobs.append((line.split()[:6], method))
    for (name, src, tgt, kind, f1, f2), method in jobs:
        A, B = os.path.join(a.data, src), os.path.join(a.data, tgt)
        out = os.path.join(a.out, name + "." + method)
        walls, mems, steps, failed = [], [], {}, None
        for _ in range(a.runs):
            p = subprocess.run(["/usr/bin/time", "-f", "%e %M", a.symaxis, "map", A, B, "--method", method, "--out", out, "--quiet"],
                               capture_output=True, text=True)
            if p.returncode != 0:
                msgs = [l for l in p.stderr.splitlines() if "error" in l] + p.stdout.splitlines()
                failed = msgs[0].split("error: ")[-1] if msgs else "exit %d" % p.returncode
                break
            wall, mem = p.stderr.strip().splitlines()[-1].split()
            walls.append(float(wall)); mems.append(int(mem) / 1024.0)
            for k, v in json.load(open(os.path.join(out, "summary.json")))["timings_s"].items():
                steps.setdefault(k, []).append(v)
        b = base.get(name, (float("nan"),) * 5)
        if failed:
            print("| %s | %s | not mapped: %s | | | | | | |" % (name, method, failed.replace("|", "/")))
            continue
        gt = {"identity": ["--gt-identity"], "rows": ["--gt-rows", os.path.join(a.data, f1), os.path.join(a.data, f2)],
              "vertex_map": ["--gt-map", os.path.join(a.data, f1)]}[kind]
        subprocess.run([a.symaxis, "eval", A, B, os.path.join(out, "map.txt")] + gt +
                       ["--geodesics", "dijkstra", "--out", out], check=True, capture_output=True)
        ev = json.load(open(os.path.join(out, "eval.json")))
        f = ev["fraction_below"]
        wall = statistics.median(walls)
        st = ", ".join("%s %.2f" % (k, statistics.median(v)) for k, v in steps.items())
        print("| %s | %s | %.3f (%.3f) | %.3f (%.3f) | %.4f (%.4f) | %.1f (%d) | %.0f× | %.0f (%d) | %s |" %
              (name, method, f["0.05"], b[0], f["0.25"], b[1], ev["mean"], b[2], wall, b[3], b[3] / wall,
               statistics.median(mems), b[4], st))
        sys.stdout.flush()
    return 0

if __name__ == "__main__":
    sys.exit(main())
