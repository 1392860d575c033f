#!/usr/bin/env python3
"""The methods of `symaxis map` on the benchmark pairs, next to the original BIM program.

For every pair of the pair list (default ../shared/baselines/pairs.tsv; --pairs FILE, same TSV
format, e.g. pairs_extended.tsv beside this script) and every method (default: the
symmetry-axis method, then the BIM mode, in the same run): `symaxis map A B --method M` RUNS
times under /usr/bin/time (median wall time and peak memory, median time of each step from
summary.json), then `symaxis eval` with the benchmark's metric (edge-graph Dijkstra, the 400
evenly chosen ground-truth pairs). Prints a markdown table per pair with the original
program's figures beside ours, then one per dataset (scape, tosca, shrec07, faust, lion_cat),
and writes the error curves: each pair's curve.csv in OUT/<pair>.<method>/, the mean curve of
each dataset per method in OUT/summary/curves_<dataset>.csv, plotted with gnuplot as
curves_<dataset>.svg/.png (one line per method) and curves_all.svg/.png (the paper's Figure 6:
colour per dataset, line style per method).

--ablation adds the paper's stage ablation (its Figure 7) as three more methods: the
symmetry-axis method without its BIM fallback (symaxis-nofallback), the same started from the
ground-truth correspondences of the on-axis feature points in place of the axis alignment
(gt-axis-pairs: `--axis-pairs`), and from those and the ground-truth off-axis feature pairs in
place of cF (gt-axis+feature-pairs: `--axis-pairs --feature-pairs`). The given pairs are built
from the benchmark's feature points (`<class>.pid` / SHREC07 `N.vts` rows and `.sym.info`:
one-index lines on the axis, two-index lines off it), so the ablation needs them: pairs
without (FAUST, lion->cat) are skipped by the two gt- methods. For the ablation the maps are
also evaluated over the 400 pairs less those whose source point was given, and over the
feature points (the metric of the paper's figure, where given points count).

usage: benchmark_methods.py SYMAXIS [--methods symaxis,bim] [--ablation] [--pairs FILE]
                            [--data DIR] [--baselines DIR] [--runs N] [--out DIR]
                            [--results DIR] [--resume | --replot]
--results DIR copies the plots, the per-dataset curves and the tables (tables.md) into DIR.
--resume keeps the jobs that an earlier run into the same --out finished (OUT/<pair>.<method>/
result.json) and runs the rest; --replot maps nothing and makes the tables and plots again
from OUT/results.json. The program may be rebuilt while this runs: a missing or busy program
is waited for (up to 2 minutes a call).
"""
import argparse, json, os, re, shutil, statistics, subprocess, sys, tempfile, time

# method name -> (arguments of `symaxis map`, ground truth given to it)
METHODS = {
    "symaxis": (["--method", "symaxis"], None),
    "bim": (["--method", "bim"], None),
    "symaxis-nofallback": (["--method", "symaxis", "--no-fallback"], None),
    "gt-axis-pairs": (["--method", "symaxis", "--no-fallback"], "axis"),
    "gt-axis+feature-pairs": (["--method", "symaxis", "--no-fallback"], "axis+feature"),
}
ABLATION = ["symaxis-nofallback", "gt-axis-pairs", "gt-axis+feature-pairs"]
DATASETS = ["scape", "tosca_noniso", "tosca", "shrec07", "faust", "lion_cat"]
# Figure 6 of the paper: SCAPE blue, Animals (TOSCA) black, Humans (SHREC'07) green; the rest ours
COLOURS = {"scape": "#1f4fd0", "tosca": "#000000", "shrec07": "#1a9a1a", "faust": "#c02aa0",
           "lion_cat": "#d07000", "other": "#808080"}
METHOD_COLOURS = ["#1f4fd0", "#d03030", "#1a9a1a", "#c02aa0", "#d07000", "#505050", "#20a0a0"]
# gnuplot dash types: symaxis solid, bim dotted (the paper's Figure 6), the others dashed
DASH = {"symaxis": 1, "bim": 3, "symaxis-nofallback": 2, "gt-axis-pairs": 4, "gt-axis+feature-pairs": 5}
# steps of summary.json -> stage of the per-dataset table
STAGES = [
    ("read+write", ["read", "write"]),
    ("work mesh", ["A: work mesh", "B: work mesh", "work meshes"]),
    ("geodesics+flattening", ["A: geodesics, features and flattening", "B: geodesics, features and flattening",
                              "geodesics and flattening"]),
    ("axes", ["A: symmetry axes", "B: symmetry axes", "A: axis descriptors", "B: axis descriptors"]),
    ("alignment", ["axis alignment"]),
    ("cF", ["features", "feature correspondences"]),
    ("extrapolation", ["conformal maps", "covering set", "blend", "carry to input",
                       "candidates", "confidence", "consistent sets"]),
]


def baseline_tables(readme):
    """The two tables of the baselines' README: the original BIM program's figures (within 0.05,
    within 0.25, mean, seconds, MB) by pair name, and BCICP's published ones (within 0.05, within
    0.25, mean) by (source stem, target stem), from its rows "| SOURCE → TARGET | ... |"."""
    bim, bcicp = {}, {}
    if not os.path.exists(readme):
        return bim, bcicp
    for line in open(readme):
        m = re.match(r"\|\s*(\w+)\s*\|\s*([\d.]+)\s*\|\s*([\d.]+)\s*\|\s*([\d.]+)\s*\|\s*(\d+)\s*\|\s*(\d+)\s*\|", line)
        if m:
            bim[m.group(1)] = tuple(float(x) for x in m.groups()[1:])
        m = re.match(r"\|\s*(\w+)\s*→\s*(\w+)\s*\|\s*([\d.]+)\s*\|\s*([\d.]+)\s*\|\s*([\d.]+)\s*\|", line)
        if m:
            bcicp[(m.group(1), m.group(2))] = tuple(float(x) for x in m.groups()[2:])
    return bim, bcicp


def read_pairs(pairs_file):
    pairs = []
    for line in open(pairs_file):
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        if len(f) < 4:
            raise SystemExit("benchmark_methods.py: %s: malformed line: %s" % (pairs_file, line.rstrip()))
        pairs.append((f + ["-", "-"])[:6])
    return pairs


def dataset_of(name, src):
    for d in DATASETS:
        if name == d or name.startswith(d + "_"):
            return d
    s = src.replace(os.sep, "/").lower()
    for key, d in (("klf11/scape/", "scape"), ("klf11/tosca/", "tosca"), ("klf11/shrec07/", "shrec07"),
                   ("faust/", "faust"), ("sumner/", "lion_cat")):
        if key in s:
            return d
    return "other"


def first_column(path):
    ids = []
    for line in open(path):
        f = line.split()
        if f and not line.startswith("#"):
            ids.append(int(float(f[0])))
    return ids


def sym_info(path):
    on_axis, mirrored = [], []
    for line in open(path):
        f = line.split()
        if not f or line.startswith("#"):
            continue
        if len(f) == 1:
            on_axis.append(int(f[0]))
        else:
            mirrored += [int(f[0]), int(f[1])]
    return on_axis, mirrored


def feature_ground_truth(data, src, tgt, kind, f1, f2):
    """The benchmark's feature points of a pair: (rows of (source, target) vertex ids, on-axis rows,
    off-axis rows, files of the feature ground truth for `symaxis eval --gt-rows`), or None."""
    s = src.replace(os.sep, "/")
    if kind == "identity" and "klf11/SCAPE/" in s:
        pid, info = "klf11/SCAPE/Corrs/1.pid", "klf11/SCAPE/Corrs/1.sym.info"
        files = (pid, pid)
    elif kind == "identity" and "klf11/TOSCA/" in s:
        cls = re.sub(r"\d+$", "", os.path.splitext(os.path.basename(s))[0])
        if cls != re.sub(r"\d+$", "", os.path.splitext(os.path.basename(tgt))[0]):
            return None
        pid, info = "klf11/TOSCA/Corrs/%s.pid" % cls, "klf11/TOSCA/Corrs/%s.sym.info" % cls
        files = (pid, pid)
    elif kind == "rows" and "klf11/SHREC07/" in s:
        info = "klf11/SHREC07/Corrs/1.sym.info"
        files = (f1, f2)
    else:
        return None
    files = tuple(os.path.join(data, f) for f in files)
    info = os.path.join(data, info)
    if not all(os.path.exists(f) for f in files + (info,)):
        return None
    a, b = first_column(files[0]), first_column(files[1])
    if len(a) != len(b):
        return None
    on_axis, mirrored = sym_info(info)
    return list(zip(a, b)), on_axis, mirrored, files


def evenly_chosen_indices(n, m=400):
    """Ground_truth.h's evenly_chosen_indices: round(linspace(0, n-1, m)), half to even, unique."""
    out = []
    if n == 0 or m == 0:
        return out
    if m == 1:
        return [0]
    den = m - 1
    for k in range(m):
        num = k * (n - 1)
        q, r2 = num // den, 2 * (num % den)
        if r2 > den or (r2 == den and q % 2 == 1):
            q += 1
        if not out or out[-1] != q:
            out.append(q)
    return out


def write_rows(path, ids):
    with open(path, "w") as f:
        for i in ids:
            f.write("%d 0 0 0\n" % i)


def read_curve(path):
    curve = []
    for line in open(path):
        f = line.strip().split(",")
        try:
            curve.append((float(f[0]), float(f[1])))
        except (ValueError, IndexError):
            pass
    return curve


def run_tool(cmd, symaxis):
    """subprocess.run, waiting (up to 2 minutes) while the program is being rebuilt: missing, not
    executable, or busy (exit 126/127 of /usr/bin/time)"""
    for attempt in range(13):
        try:
            p = subprocess.run(cmd, capture_output=True, text=True)
            if p.returncode not in (126, 127) and os.access(symaxis, os.X_OK):
                return p
        except OSError as e:
            if attempt == 12:
                raise RuntimeError("cannot run %s: %s" % (cmd[0], e))
        time.sleep(10)
    return p


def run_eval(symaxis, A, B, mapfile, gt, out):
    p = run_tool([symaxis, "eval", A, B, mapfile] + gt + ["--geodesics", "dijkstra", "--out", out], symaxis)
    if p.returncode != 0:
        raise RuntimeError("symaxis eval failed: " + (p.stderr.strip() or p.stdout.strip()))
    return json.load(open(os.path.join(out, "eval.json")))


def map_usage(symaxis):
    p = subprocess.run([symaxis, "map"], capture_output=True, text=True)
    return p.stdout + p.stderr


def med(v):
    return statistics.median(v) if v else float("nan")


def mean(v):
    return sum(v) / len(v) if v else float("nan")


def fmt(x, f="%.3f"):
    return "–" if x is None or x != x else f % x


def stage_times(steps):
    """Median step times of one job, summed into the stages of STAGES (rest: fallback, other)."""
    out, used = {}, set()
    for stage, keys in STAGES:
        ks = [k for k in keys if k in steps]
        if ks:
            out[stage] = sum(steps[k] for k in ks)
            used.update(ks)
    fb = [k for k in steps if k.startswith("fallback:")]
    if fb:
        out["fallback"] = sum(steps[k] for k in fb)
        used.update(fb)
    rest = [k for k in steps if k not in used]
    if rest:
        out["other"] = sum(steps[k] for k in rest)
    return out


def lighter(colour):
    """colour mixed half with white (the dotted BIM line drawn over the solid one of its dataset)"""
    r, g, b = (int(colour[i:i + 2], 16) for i in (1, 3, 5))
    return "#%02x%02x%02x" % ((r + 255) // 2, (g + 255) // 2, (b + 255) // 2)


def plural(n, word):
    return "%d %s%s" % (n, word, "" if n == 1 else "s")


def gnuplot(script, where):
    p = subprocess.run(["gnuplot"], input=script, capture_output=True, text=True, cwd=where)
    if p.returncode != 0:
        print("benchmark_methods.py: gnuplot failed: %s" % p.stderr.strip(), file=sys.stderr)
        return False
    return True


def plot(where, stem, title, lines, key="right bottom"):
    """lines: (csv file, column, title, colour, dash type, width); writes stem.svg and stem.png."""
    if not shutil.which("gnuplot"):
        return False
    ok = True
    for term, ext in (("svg size 640,480 font 'Helvetica,13' dynamic background rgb 'white'", "svg"),
                      ("pngcairo size 640,480 font 'Helvetica,11'", "png")):
        s = ["set terminal %s" % term, "set output '%s.%s'" % (stem, ext),
             "set datafile separator ','", "set title '%s'" % title.replace("'", "''"),
             "set xlabel 'Geodesic error'", "set ylabel 'Fraction of correspondences'",
             "set xrange [0:0.25]", "set yrange [0:1]", "set xtics 0.05", "set ytics 0.2",
             "set grid lc rgb '#dddddd'", "set key %s" % key, "set termoption noenhanced"]
        # solid lines first, so that dotted and dashed ones stay visible where the curves agree
        order = sorted(lines, key=lambda l: l[4] != 1)
        plots = ["'%s' using 1:%d with lines lw %g dt %d lc rgb '%s' title '%s'" %
                 (f, col, w, dt, c, t.replace("'", "''")) for f, col, t, c, dt, w in order]
        s.append("plot " + ", \\\n     ".join(plots))
        ok = gnuplot("\n".join(s) + "\n", where) and ok
    return ok


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.normpath(os.path.join(here, "..", "..", ".."))
    ap = argparse.ArgumentParser(description="the methods of symaxis map on benchmark pairs")
    ap.add_argument("symaxis")
    ap.add_argument("--data", default=os.environ.get("SYMAXIS_DATA_DIR", os.path.join(repo, "..", "shared", "data")))
    ap.add_argument("--baselines", default=os.path.join(repo, "..", "shared", "baselines"))
    ap.add_argument("--pairs", default=None, help="pair list (default: BASELINES/pairs.tsv)")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--methods", default="symaxis,bim",
                    help="comma-separated: " + ", ".join(METHODS) + " (other names: symaxis map --method NAME)")
    ap.add_argument("--ablation", action="store_true", help="add the methods " + ", ".join(ABLATION))
    ap.add_argument("--out", default=None)
    ap.add_argument("--results", default=None, help="copy plots, dataset curves and tables here")
    ap.add_argument("--resume", action="store_true",
                    help="keep the jobs of an earlier run into the same OUT (their result.json), run the others")
    ap.add_argument("--replot", action="store_true",
                    help="map nothing: tables and plots again from OUT/results.json of an earlier run")
    a = ap.parse_args()
    pairs_file = a.pairs or os.path.join(a.baselines, "pairs.tsv")
    if not os.path.exists(pairs_file) or not os.path.isdir(a.data):
        print("benchmark_methods.py: no benchmark data (%s, %s): nothing to do" % (pairs_file, a.data))
        return 0
    if a.replot and not a.out:
        raise SystemExit("benchmark_methods.py: --replot needs --out DIR of an earlier run")
    out_root = a.out or tempfile.mkdtemp(prefix="symaxis_bim_")
    os.makedirs(out_root, exist_ok=True)
    methods = [m for m in a.methods.split(",") if m]
    if a.ablation:
        methods += [m for m in ABLATION if m not in methods]
    notes = []
    if not a.replot and any(METHODS.get(m, (None, None))[1] for m in methods):
        usage = map_usage(a.symaxis)
        if "--axis-pairs" not in usage or "--feature-pairs" not in usage:
            dropped = [m for m in methods if METHODS.get(m, (None, None))[1]]
            methods = [m for m in methods if m not in dropped]
            msg = "symaxis has no --axis-pairs: ablation skipped (%s)" % ", ".join(dropped)
            print(msg)
            notes.append(msg)
    base, bcicp = baseline_tables(os.path.join(a.baselines, "README.md"))
    pairs = read_pairs(pairs_file)
    tables = []

    def emit(line=""):
        print(line)
        tables.append(line)
        sys.stdout.flush()

    emit("| pair | method | ≤ 0.05 (BIM) | ≤ 0.25 (BIM) | mean (BIM) | seconds (BIM) | ratio | peak MB (BIM) | steps (median s) |")
    emit("|---|---|---|---|---|---|---|---|---|")
    results = []
    skipped_ablation = []
    if a.replot:
        saved = json.load(open(os.path.join(out_root, "results.json")))
        methods, results, notes = saved["methods"], saved["results"], saved["notes"]
        skipped_ablation = [tuple(x) for x in saved["skipped_ablation"]]
        a.ablation = a.ablation or any(m in ABLATION for m in methods)
        pairs = []
    for name, src, tgt, kind, f1, f2 in pairs:
        A, B = os.path.join(a.data, src), os.path.join(a.data, tgt)
        dataset = dataset_of(name, src)
        fgt = feature_ground_truth(a.data, src, tgt, kind, f1, f2)
        for method in methods:
            args, given = METHODS.get(method, (["--method", method], None))
            if given and fgt is None:
                skipped_ablation.append((name, method))
                continue
            out = os.path.join(out_root, name + "." + method)
            os.makedirs(out, exist_ok=True)
            record = os.path.join(out, "result.json")
            if a.resume and os.path.exists(record):
                r = json.load(open(record))
                results.append(r)
                emit(r["row"])
                continue
            given_rows = []
            extra = []
            if given:
                rows, on_axis, mirrored, _ = fgt
                with open(os.path.join(out, "axis_pairs.txt"), "w") as f:
                    f.write("# ground-truth on-axis features: vertex of %s, vertex of %s\n" % (src, tgt))
                    for k in on_axis:
                        f.write("%d %d\n" % rows[k])
                extra += ["--axis-pairs", os.path.join(out, "axis_pairs.txt")]
                given_rows = list(on_axis)
                if given == "axis+feature":
                    with open(os.path.join(out, "feature_pairs.txt"), "w") as f:
                        f.write("# ground-truth off-axis features: vertex of %s, vertex of %s\n" % (src, tgt))
                        for k in mirrored:
                            f.write("%d %d\n" % rows[k])
                    extra += ["--feature-pairs", os.path.join(out, "feature_pairs.txt")]
                    given_rows += mirrored
            walls, mems, steps, failed = [], [], {}, None
            for _ in range(a.runs):
                cmd = ["/usr/bin/time", "-f", "%e %M", a.symaxis, "map", A, B] + args + extra + ["--out", out, "--quiet"]
                p = run_tool(cmd, a.symaxis)
                if p.returncode != 0:
                    msgs = [l for l in p.stderr.splitlines() if "error" in l or "usage" in l or "unknown" in l] + \
                           p.stdout.splitlines()
                    failed = msgs[0].split("error: ")[-1] if msgs else "exit %d" % p.returncode
                    break
                wall, mem = p.stderr.strip().splitlines()[-1].split()
                walls.append(float(wall)); mems.append(int(mem) / 1024.0)
                for k, v in json.load(open(os.path.join(out, "summary.json")))["timings_s"].items():
                    steps.setdefault(k, []).append(v)
            b = base.get(name)
            bc = bcicp.get((os.path.splitext(os.path.basename(src))[0], os.path.splitext(os.path.basename(tgt))[0]))
            r = {"pair": name, "dataset": dataset, "method": method, "failed": failed}
            results.append(r)
            if failed:
                r["row"] = "| %s | %s | not mapped: %s | | | | | | |" % (name, method, failed.replace("|", "/"))
                emit(r["row"])
                json.dump(r, open(record, "w"))
                continue
            gt = {"identity": ["--gt-identity"], "rows": ["--gt-rows", os.path.join(a.data, f1), os.path.join(a.data, f2)],
                  "rows_1based": ["--gt-rows-1based", os.path.join(a.data, f1), os.path.join(a.data, f2)],
                  "vertex_map": ["--gt-map", os.path.join(a.data, f1)]}[kind]
            mapfile = os.path.join(out, "map.txt")
            try:
                ev = run_eval(a.symaxis, A, B, mapfile, gt, out)
            except RuntimeError as e:
                r["failed"] = str(e).splitlines()[0]
                r["row"] = "| %s | %s | not evaluated: %s | | | | | | |" % (name, method, r["failed"].replace("|", "/"))
                emit(r["row"])
                json.dump(r, open(record, "w"))
                continue
            fb = ev["fraction_below"]
            wall = med(walls)
            st = {k: med(v) for k, v in steps.items()}
            r.update({"f05": fb["0.05"], "f25": fb["0.25"], "mean": ev["mean"], "wall": wall, "mem": med(mems),
                      "steps": st, "curve": read_curve(os.path.join(out, "curve.csv")),
                      "map_method": None})
            try:
                r["map_method"] = json.load(open(os.path.join(out, "summary.json"))).get("method")
            except (OSError, ValueError):
                pass
            if fgt is not None and (a.ablation or given):
                # the ablation's other views: the 400 less the given points, and the feature points
                rows = fgt[0]
                given_src = set(rows[k][0] for k in given_rows)
                try:
                    if kind == "identity":
                        keep = [i for i in evenly_chosen_indices(ev["number_of_ground_truth_pairs"]) if i not in given_src]
                        fa = fb_ = os.path.join(out, "gt_not_given.txt")
                        write_rows(fa, keep)
                    else:
                        keep = [k for k in evenly_chosen_indices(len(rows)) if k not in set(given_rows)]
                        fa, fb_ = os.path.join(out, "gt_not_given_a.txt"), os.path.join(out, "gt_not_given_b.txt")
                        write_rows(fa, [rows[k][0] for k in keep])
                        write_rows(fb_, [rows[k][1] for k in keep])
                    if keep:
                        ex = run_eval(a.symaxis, A, B, mapfile, ["--gt-rows", fa, fb_, "--pairs", "all"],
                                      os.path.join(out, "not_given"))
                        r.update({"x05": ex["fraction_below"]["0.05"], "xmean": ex["mean"], "xn": ex["number_of_pairs"]})
                    else:
                        r.update({"x05": float("nan"), "xmean": float("nan"), "xn": 0})
                    fe = run_eval(a.symaxis, A, B, mapfile, ["--gt-rows", fgt[3][0], fgt[3][1], "--pairs", "all"],
                                  os.path.join(out, "features"))
                    r.update({"p05": fe["fraction_below"]["0.05"], "pmean": fe["mean"], "pn": fe["number_of_pairs"],
                              "given": len(given_rows)})
                except RuntimeError as e:
                    notes.append("%s %s: %s" % (name, method, str(e).splitlines()[0]))
            stxt = ", ".join("%s %.2f" % (k, v) for k, v in st.items())
            if b:
                r["row"] = ("| %s | %s | %.3f (%.3f) | %.3f (%.3f) | %.4f (%.4f) | %.1f (%d) | %.0f× | %.0f (%d) | %s |" %
                     (name, method, fb["0.05"], b[0], fb["0.25"], b[1], ev["mean"], b[2], wall, b[3], b[3] / wall,
                      r["mem"], b[4], stxt))
            elif bc:
                r["row"] = ("| %s | %s | %.3f (BCICP %.3f) | %.3f (BCICP %.3f) | %.4f (BCICP %.4f) | %.1f (–) | | %.0f (–) | %s |" %
                     (name, method, fb["0.05"], bc[0], fb["0.25"], bc[1], ev["mean"], bc[2], wall, r["mem"], stxt))
            else:
                r["row"] = ("| %s | %s | %.3f (–) | %.3f (–) | %.4f (–) | %.1f (–) | | %.0f (–) | %s |" %
                     (name, method, fb["0.05"], fb["0.25"], ev["mean"], wall, r["mem"], stxt))
            emit(r["row"])
            json.dump(r, open(record, "w"))

    if a.replot:
        for r in results:
            emit(r["row"])
    else:
        json.dump({"pairs_file": pairs_file, "runs": a.runs, "methods": methods, "results": results,
                   "notes": notes, "skipped_ablation": skipped_ablation},
                  open(os.path.join(out_root, "results.json"), "w"), indent=1)

    # per dataset: mean curves, table, plots
    summary = os.path.join(out_root, "summary")
    os.makedirs(summary, exist_ok=True)
    present = [d for d in DATASETS + ["other"] if any(r["dataset"] == d for r in results)]
    emit()
    emit("Per dataset (means over the mapped pairs; time and memory: medians over them; stages: median seconds)")
    emit()
    emit("| dataset | method | pairs | ≤ 0.05 | ≤ 0.25 | mean error | median s | median peak MB | median s per stage |")
    emit("|---|---|---|---|---|---|---|---|---|")
    plotted, all_lines = [], []
    for d in present:
        lines = []
        cols = []
        curves = {}
        for mi, m in enumerate(methods):
            rs = [r for r in results if r["dataset"] == d and r["method"] == m]
            ok = [r for r in rs if not r["failed"]]
            if not rs:
                continue
            stages = {}
            for r in ok:
                for k, v in stage_times(r["steps"]).items():
                    stages.setdefault(k, []).append(v)
            order = [s for s, _ in STAGES] + ["fallback", "other"]
            stxt = ", ".join("%s %.2f" % (s, med(stages[s])) for s in order if s in stages)
            emit("| %s | %s | %d/%d | %s | %s | %s | %s | %s | %s |" %
                 (d, m, len(ok), len(rs), fmt(mean([r["f05"] for r in ok])), fmt(mean([r["f25"] for r in ok])),
                  fmt(mean([r["mean"] for r in ok]), "%.4f"), fmt(med([r["wall"] for r in ok]), "%.1f"),
                  fmt(med([r["mem"] for r in ok]), "%.0f"), stxt))
            if ok:
                th = [t for t, _ in ok[0]["curve"]]
                curves[m] = [mean([r["curve"][i][1] for r in ok if len(r["curve"]) > i]) for i in range(len(th))]
                cols.append(m)
        if not cols:
            continue
        csv = os.path.join(summary, "curves_%s.csv" % d)
        th = [t for t, _ in next(r for r in results if r["dataset"] == d and not r["failed"])["curve"]]
        with open(csv, "w") as f:
            f.write("threshold," + ",".join(cols) + "\n")
            for i, t in enumerate(th):
                f.write("%g," % t + ",".join("%.6f" % curves[m][i] for m in cols) + "\n")
        for ci, m in enumerate(cols):
            lines.append((os.path.basename(csv), ci + 2, m, METHOD_COLOURS[methods.index(m) % len(METHOD_COLOURS)],
                          DASH.get(m, 1 + ci % 5), 3 if DASH.get(m, 1 + ci % 5) == 1 else 2))
            if m in ("symaxis", "bim"):
                c = COLOURS.get(d, "#808080")
                all_lines.append((os.path.basename(csv), ci + 2, "%s, %s" % (d, m), c if m == "symaxis" else lighter(c),
                                  DASH[m], 3 if m == "symaxis" else 2))
        n = len(set(r["pair"] for r in results if r["dataset"] == d and not r["failed"]))
        if plot(summary, "curves_%s" % d, "%s (%s)" % (d, plural(n, "pair")), lines):
            plotted += ["curves_%s.svg" % d, "curves_%s.png" % d]
    if all_lines and plot(summary, "curves_all", "symmetry-axis method (solid) and BIM mode (dotted, lighter)", all_lines):
        plotted += ["curves_all.svg", "curves_all.png"]

    # the stage ablation (Figure 7 of the paper), on the pairs with feature ground truth
    abl = [r for r in results if "p05" in r]
    if a.ablation or any(METHODS.get(m, (None, None))[1] for m in methods):
        emit()
        emit("Stage ablation (the paper's Figure 7): pairs with feature ground truth; \"not given\": the 400 "
             "pairs less those whose source point was given; \"features\": the benchmark's feature points "
             "(the paper's metric: given points count)")
        emit()
        emit("| dataset | method | pairs | given | ≤ 0.05 | ≤ 0.25 | mean error | ≤ 0.05 not given | mean not given | "
             "≤ 0.05 features | mean features |")
        emit("|---|---|---|---|---|---|---|---|---|---|---|")
        for d in present:
            eligible = set(r["pair"] for r in abl if r["dataset"] == d)
            if not eligible:
                continue
            cols, curves = [], {}
            for m in methods:
                rs = [r for r in results if r["dataset"] == d and r["method"] == m and r["pair"] in eligible]
                ok = [r for r in rs if "p05" in r]
                if not rs:
                    continue
                emit("| %s | %s | %d/%d | %s | %s | %s | %s | %s | %s | %s | %s |" %
                     (d, m, len(ok), len(rs), fmt(mean([r["given"] for r in ok]), "%.0f") + " of " +
                      fmt(mean([r["pn"] for r in ok]), "%.0f"),
                      fmt(mean([r["f05"] for r in ok])), fmt(mean([r["f25"] for r in ok])),
                      fmt(mean([r["mean"] for r in ok]), "%.4f"),
                      fmt(mean([r["x05"] for r in ok if r["xn"]])), fmt(mean([r["xmean"] for r in ok if r["xn"]]), "%.4f"),
                      fmt(mean([r["p05"] for r in ok])), fmt(mean([r["pmean"] for r in ok]), "%.4f")))
                if ok:
                    th = [t for t, _ in ok[0]["curve"]]
                    curves[m] = [mean([r["curve"][i][1] for r in ok]) for i in range(len(th))]
                    cols.append(m)
            if not cols:
                continue
            csv = os.path.join(summary, "ablation_%s.csv" % d)
            with open(csv, "w") as f:
                f.write("threshold," + ",".join(cols) + "\n")
                for i, t in enumerate(th):
                    f.write("%g," % t + ",".join("%.6f" % curves[m][i] for m in cols) + "\n")
            lines = [(os.path.basename(csv), ci + 2, m, METHOD_COLOURS[methods.index(m) % len(METHOD_COLOURS)],
                      DASH.get(m, 1), 2) for ci, m in enumerate(cols)]
            if plot(summary, "ablation_%s" % d, "%s: ground truth given at each stage (%s)" % (d, plural(len(eligible), "pair")),
                    lines):
                plotted += ["ablation_%s.svg" % d, "ablation_%s.png" % d]
        skipped = sorted(set(p for p, m in skipped_ablation))
        if skipped:
            emit()
            emit("Ablation skipped (no feature ground truth): " + ", ".join(skipped))
    for n in notes:
        emit()
        emit("Note: " + n)

    with open(os.path.join(summary, "tables.md"), "w") as f:
        f.write("\n".join(tables) + "\n")
    if a.results:
        os.makedirs(a.results, exist_ok=True)
        for f in sorted(os.listdir(summary)):
            if f.endswith((".svg", ".png", ".csv", ".md")):
                shutil.copy(os.path.join(summary, f), os.path.join(a.results, f))
    print("\nwrote %s (per pair: <pair>.<method>/curve.csv; per dataset: summary/curves_*.csv, %s, tables.md)" %
          (out_root, ", ".join(plotted) if plotted else "no plots (gnuplot missing or failed)"), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
