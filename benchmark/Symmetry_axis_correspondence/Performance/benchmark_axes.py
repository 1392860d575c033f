#!/usr/bin/env python3
"""Times each step of `symaxis axes` (the timings_s of axes.json) on 17 meshes of the data folder.

usage: benchmark_axes.py BUILD_DIR [--runs 5] [--data DIR]
Prints a markdown table of the medians over the runs, one row per mesh. The data folder is
--data, else $SYMAXIS_DATA_DIR, else ../shared/data beside the repository; meshes that are
absent are listed as such.
"""
import argparse, json, os, statistics, subprocess, sys, tempfile

MESHES = ["cgal/camel.off", "cgal/cow.off", "cgal/elk.off", "cgal/elephant.off",
          "odedstein/spot/spot.obj", "odedstein/penguin/penguin.obj",
          "odedstein/koala/koala_low_resolution.obj", "odedstein/plane/plane.obj",
          "odedstein/human/human_man.obj", "klf11/TOSCA/Meshes/cat0.off",
          "klf11/TOSCA/Meshes/dog0.off", "klf11/TOSCA/Meshes/horse0.off",
          "klf11/TOSCA/Meshes/wolf0.off", "klf11/TOSCA/Meshes/centaur0.off",
          "klf11/TOSCA/Meshes/david0.off", "klf11/SCAPE/Meshes/mesh000.off",
          "klf11/SHREC07/Meshes/1.off"]
STEPS = ["read", "work mesh", "planes", "spatial indices", "symmetry map", "axis curve", "write"]

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--data", default=None)
    a = ap.parse_args()
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
    data = a.data or os.environ.get("SYMAXIS_DATA_DIR") or os.path.join(repo, "..", "shared", "data")
    exe = os.path.join(a.build, "examples", "Symmetry_axis_correspondence", "symaxis")
    if not os.path.isdir(data):
        print(f"benchmark_axes: data folder {data} absent: nothing measured")
        return 0
    print(f"| mesh | input v | work v | axes | best delta | " + " | ".join(STEPS) + " | axes total (after reading) |")
    print("|---|" + "---|" * (len(STEPS) + 5))
    for m in MESHES:
        path = os.path.join(data, m)
        if not os.path.exists(path):
            print(f"| {m} | absent |")
            continue
        times = {s: [] for s in STEPS}
        totals = []
        info = None
        for _ in range(a.runs):
            with tempfile.TemporaryDirectory() as out:
                r = subprocess.run([exe, "axes", path, "--out", out], capture_output=True, text=True)
                if r.returncode not in (0, 3):
                    print(f"| {m} | exit {r.returncode}: {r.stderr.strip()[:80]} |")
                    break
                if r.returncode == 3:
                    best = r.stdout.strip().splitlines()[-1]
                    info = ("-", "-", 0, best.split("best delta")[1].split()[0])
                    break
                j = json.load(open(os.path.join(out, "axes.json")))
                t = j["timings_s"]
                for s in STEPS:
                    times[s].append(t.get(s, 0.0))
                totals.append(sum(v for k, v in t.items() if k != "read"))
                info = (j["input_vertices"], j["work_vertices"], len(j["axes"]), f'{j["axes"][0]["delta"]:.4f}')
        if info is None:
            continue
        if not totals:
            print(f"| {m} | {info[0]} | {info[1]} | 0 (exit 3) | {info[3]} |" + " |" * (len(STEPS) + 1))
            continue
        med = [statistics.median(times[s]) for s in STEPS]
        print(f"| {m} | {info[0]} | {info[1]} | {info[2]} | {info[3]} | " +
              " | ".join(f"{x:.3f}" for x in med) + f" | {statistics.median(totals):.3f} |")
    return 0

if __name__ == "__main__":
    sys.exit(main())
