#!/usr/bin/env python3
"""Robustness benchmark: every mesh of the data folder (and of a generated bad-input corpus)
through `symaxis info`, `axes` (each --kind), `wrap`, and `align` and `map` against a fixed mesh
of its class, in the manner of CGAL Alpha_wrap_3's robustness benchmark. For each run: the outcome, the exit
code, the seconds and the peak memory. Prints a markdown table per model and the success rate
per command: a run succeeds when it exits 0, or 2 (a bad input, reported), or 3 (no symmetry),
within the time limit; exit 4 (internal error), a signal or a timeout are failures.

usage: run_robustness.py SYMAXIS [--data DIR] [--corpus DIR] [--out DIR] [--timeout S]
                         [--commands info,axes,wrap,align,map] [--wraps auto] [--only SUBSTRING]
The data folder is --data, else $SYMAXIS_DATA_DIR, else ../shared/data beside the repository;
messages name its files DATA/..., the corpus's corpus/... .
--corpus names a folder of generated files (symaxis_write_bad_inputs DIR writes one).
Results are appended to OUT/results.csv as they come (a rerun skips what is there).
"""
import argparse, csv, os, re, subprocess, sys, tempfile, time

MESH_EXT = (".off", ".obj", ".ply", ".stl")
OK_CODES = {0: "ok", 2: "input error", 3: "no symmetry", 5: "no picture"}


def partner(rel, all_meshes, data):
    """The fixed mesh a model is mapped to: one of its class (its folder's first other mesh,
    TOSCA by class name, the gorilla <-> people pairs of tosca_nonisometric), CGAL's cow for the
    soups and for a model alone in its folder."""
    cow = "cgal/cow.off"
    folder = os.path.dirname(rel)
    name = os.path.basename(rel)
    if rel.startswith("soups/") or rel.startswith("corpus/"):
        return cow
    if rel.startswith("tosca_nonisometric/"):
        return "tosca_nonisometric/8_man_01.off" if "gorilla" in name else "tosca_nonisometric/8_gorilla_01.off"
    if "TOSCA" in folder:
        cls = re.sub(r"\d+$", "", os.path.splitext(name)[0])
        same = sorted(m for m in all_meshes if os.path.dirname(m) == folder and m != rel
                      and re.sub(r"\d+$", "", os.path.splitext(os.path.basename(m))[0]) == cls)
        return same[0] if same else cow
    if rel.startswith("cgal/"):
        return "cgal/camel.off" if name == "cow.off" else cow
    same = sorted(m for m in all_meshes if os.path.dirname(m) == folder and m != rel)
    return same[0] if same else cow


def run(cmd, timeout):
    t = time.time()
    try:
        p = subprocess.run(["/usr/bin/time", "-f", "%e %M"] + cmd, capture_output=True, text=True,
                           timeout=timeout, errors="replace")
    except subprocess.TimeoutExpired:
        return "timeout", None, time.time() - t, None, ""
    lines = p.stderr.strip().splitlines()
    seconds, mb = time.time() - t, None
    if lines and re.match(r"^[0-9.]+ [0-9]+$", lines[-1]):
        s, k = lines[-1].split()
        seconds, mb = float(s), int(k) / 1024.0
        lines = lines[:-1]
    code = p.returncode
    if code < 0 or (code > 128 and code != 255):
        outcome = "CRASH (signal %d)" % (-code if code < 0 else code - 128)
    elif code == 4:
        outcome = "INTERNAL ERROR"
    else:
        outcome = OK_CODES.get(code, "exit %d" % code)
    lines = [l for l in lines if not l.startswith("Command exited with non-zero status")]  # /usr/bin/time's
    message = next((l for l in lines if "error" in l), lines[-1] if lines else "")
    return outcome, code, seconds, mb, message.strip()[:160]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("symaxis")
    ap.add_argument("--data")
    ap.add_argument("--corpus")
    ap.add_argument("--out", default="robustness")
    ap.add_argument("--timeout", type=float, default=180)
    ap.add_argument("--commands", default="info,axes,wrap,align,map")
    ap.add_argument("--kinds", default="auto,extrinsic,intrinsic")
    ap.add_argument("--wraps", default="auto")
    ap.add_argument("--only", default="")
    a = ap.parse_args()
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
    data = a.data or os.environ.get("SYMAXIS_DATA_DIR") or os.path.join(repo, "..", "shared", "data")
    if not os.path.isdir(data):
        print("run_robustness: data folder %s absent: nothing measured" % data)
        return 0
    meshes = []
    for root, _, files in os.walk(data):
        for f in files:
            if f.lower().endswith(MESH_EXT):
                meshes.append(os.path.relpath(os.path.join(root, f), data))
    meshes.sort()
    paths = {m: os.path.join(data, m) for m in meshes}
    if a.corpus:
        for f in sorted(os.listdir(a.corpus)):
            if f == "manifest.tsv":
                continue
            rel = "corpus/" + f
            meshes.append(rel)
            paths[rel] = os.path.join(a.corpus, f)
    paths["cgal/cow.off"] = paths.get("cgal/cow.off", os.path.join(data, "cgal", "cow.off"))
    os.makedirs(a.out, exist_ok=True)
    results_file = os.path.join(a.out, "results.csv")
    done = set()
    if os.path.exists(results_file):
        for r in csv.DictReader(open(results_file)):
            done.add((r["model"], r["command"]))
    new = not os.path.exists(results_file)
    out = open(results_file, "a", newline="")
    w = csv.writer(out)
    if new:
        w.writerow(["model", "command", "outcome", "exit", "seconds", "peak_mb", "message"])
    work = tempfile.mkdtemp(prefix="symaxis_robustness_")
    commands = a.commands.split(",")
    for m in meshes:
        if a.only and a.only not in m:
            continue
        runs = []
        for wrap in a.wraps.split(","):
            suffix = "" if wrap == "auto" else " --wrap " + wrap
            if "info" in commands:
                runs.append(("info" + suffix, ["info", paths[m], "--wrap", wrap]))
            if "axes" in commands:
                for k in a.kinds.split(","):
                    runs.append(("axes --kind %s%s" % (k, suffix),
                                 ["axes", paths[m], "--kind", k, "--wrap", wrap, "--out", os.path.join(work, "axes")]))
            if "align" in commands:
                p = partner(m, meshes, data)
                runs.append(("align" + suffix, ["align", paths[m], paths[p], "--wrap", wrap, "--quiet",
                                                 "--out", os.path.join(work, "align")]))
            if "map" in commands:
                p = partner(m, meshes, data)
                runs.append(("map" + suffix, ["map", paths[m], paths[p], "--wrap", wrap, "--quiet",
                                               "--out", os.path.join(work, "map")]))
        if "wrap" in commands:
            runs.append(("wrap", ["wrap", paths[m], os.path.join(work, "wrap.off")]))
        for name, cmd in runs:
            if (m, name) in done:
                continue
            outcome, code, seconds, mb, message = run([a.symaxis] + cmd, a.timeout)
            # the table names files by their place in the data folder or the corpus, not by
            # this machine's paths
            for folder, name in ((work, "OUT"), (a.corpus, "corpus"), (data, "DATA")):
                if folder:
                    message = message.replace(folder.rstrip("/") + "/", name + "/")
            w.writerow([m, name, outcome, "" if code is None else code, "%.2f" % seconds,
                        "" if mb is None else "%.0f" % mb, message])
            out.flush()
            print("%-48s %-28s %-16s %6.1f s %s" % (m, name, outcome, seconds,
                                                     "" if mb is None else "%.0f MB" % mb), flush=True)
    out.close()
    report(results_file, os.path.join(a.out, "report.md"))
    print(open(os.path.join(a.out, "report.md")).read())


def report(results_file, report_file):
    rows = list(csv.DictReader(open(results_file)))
    commands = []
    for r in rows:
        if r["command"] not in commands:
            commands.append(r["command"])
    models = []
    for r in rows:
        if r["model"] not in models:
            models.append(r["model"])
    cell = {(r["model"], r["command"]): r for r in rows}
    with open(report_file, "w") as f:
        f.write("| command | runs | succeeded | rate | internal errors | crashes | timeouts | median s | max s | max MB |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|\n")
        for c in commands:
            rs = [r for r in rows if r["command"] == c]
            good = [r for r in rs if r["outcome"] in OK_CODES.values()]
            secs = sorted(float(r["seconds"]) for r in rs)
            mbs = [float(r["peak_mb"]) for r in rs if r["peak_mb"]]
            f.write("| %s | %d | %d | %.1f%% | %d | %d | %d | %.1f | %.1f | %s |\n" % (
                c, len(rs), len(good), 100.0 * len(good) / max(1, len(rs)),
                sum(r["outcome"] == "INTERNAL ERROR" for r in rs), sum(r["outcome"].startswith("CRASH") for r in rs),
                sum(r["outcome"] == "timeout" for r in rs), secs[len(secs) // 2] if secs else 0,
                secs[-1] if secs else 0, "%.0f" % max(mbs) if mbs else ""))
        f.write("\n| model | " + " | ".join(commands) + " |\n|---|" + "---|" * len(commands) + "\n")
        for m in models:
            cells = []
            for c in commands:
                r = cell.get((m, c))
                if r is None:
                    cells.append("")
                    continue
                short = {"ok": "ok", "input error": "input", "no symmetry": "none"}.get(r["outcome"], "**%s**" % r["outcome"])
                cells.append("%s %s s %s MB" % (short, r["seconds"], r["peak_mb"]))
            f.write("| %s | %s |\n" % (m, " | ".join(cells)))


if __name__ == "__main__":
    sys.exit(main())
