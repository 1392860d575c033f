#!/usr/bin/env python3
"""A run of `symaxis map` ended by a signal while it writes leaves, under each output's name,
either a complete file or none (or the complete file of the run before): never a partial one.
Each output is written under a temporary name and renamed when complete; SIGINT and SIGTERM also
remove the temporary files, SIGKILL cannot, but leaves them under their temporary names only.

The runs are killed at several delays after the progress line "writing", with SIGKILL, SIGTERM
and SIGINT, in an empty folder and in a folder holding a previous run's outputs; after each,
every output present is parsed and checked whole.

usage: check_interrupted_outputs.py SYMAXIS CGAL_DATA_ARCHIVE WORK_DIR
(A and B are CGAL's camel and cow, from Debian's libcgal-demo archive of CGAL's data.)
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tarfile
import time


def count_lines(path):
    with open(path, "rb") as f:
        data = f.read()
    if data and not data.endswith(b"\n"):
        raise ValueError("does not end with a newline")
    return data.count(b"\n")


def check_ply(path):
    with open(path, "rb") as f:
        data = f.read()
    head, _, body = data.partition(b"end_header\n")
    nv = nf = None
    for line in head.decode().splitlines():
        w = line.split()
        if w[:2] == ["element", "vertex"]:
            nv = int(w[2])
        if w[:2] == ["element", "face"]:
            nf = int(w[2])
    lines = body.decode().splitlines()
    if nv is None or nf is None or len(lines) != nv + nf or not body.endswith(b"\n"):
        raise ValueError("%s vertices and %s faces announced, %d lines" % (nv, nf, len(lines)))
    if any(len(l.split()) != 4 for l in lines[nv:]):
        raise ValueError("a face line is cut")


def check_folder(folder, n_source, allow_temporary):
    problems = []
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name)
        try:
            if name.startswith(".partial-"):
                if not allow_temporary:
                    problems.append("temporary file left: %s" % name)
            elif name in ("map.txt", "p2p.txt"):
                n = count_lines(path)
                cols = 5 if name == "map.txt" else 1
                with open(path) as f:
                    bad = [l for l in f if len(l.split()) != cols]
                if n != n_source or bad:
                    raise ValueError("%d lines for %d vertices, %d malformed" % (n, n_source, len(bad)))
            elif name.endswith(".json"):
                json.load(open(path))
            elif name.endswith(".ply"):
                check_ply(path)
        except (ValueError, OSError) as e:
            problems.append("%s: %s" % (name, e))
    return problems


def main():
    symaxis, archive, work = sys.argv[1:4]
    if not os.path.exists(archive):
        print("skipped: no %s (Debian's libcgal-demo)" % archive)
        return
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    with tarfile.open(archive) as t:
        for m in ("data/meshes/camel.off", "data/meshes/cow.off"):
            t.extract(m, work)
    a, b = (os.path.join(work, "data", "meshes", m) for m in ("camel.off", "cow.off"))
    cmd = [symaxis, "map", a, b, "--vertices", "2000"]
    # a complete run, for the number of source vertices and the previous outputs
    previous = os.path.join(work, "previous")
    subprocess.run(cmd + ["--out", previous, "--quiet"], check=True)
    n_source = count_lines(os.path.join(previous, "map.txt"))
    expected = set(os.listdir(previous))
    problems, kills, hits = [], 0, 0
    for sig in (signal.SIGKILL, signal.SIGTERM, signal.SIGINT):
        for start in ("empty", "previous"):
            for delay in (0.0, 0.01, 0.03, 0.1):
                folder = os.path.join(work, "%s_%s_%g" % (sig.name, start, delay))
                if start == "previous":
                    shutil.copytree(previous, folder)
                p = subprocess.Popen(cmd + ["--out", folder], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                     text=True)
                for line in p.stderr:
                    if "writing" in line:
                        break
                time.sleep(delay)
                p.send_signal(sig)
                p.stderr.close()
                code = p.wait()
                kills += 1
                os.makedirs(folder, exist_ok=True)
                present = set(n for n in os.listdir(folder) if not n.startswith(".partial-"))
                if code < 0 and present != expected:
                    hits += 1  # ended while the outputs were not all there: the case of interest
                for q in check_folder(folder, n_source, allow_temporary=sig == signal.SIGKILL):
                    problems.append("%s, %s folder, %g s after 'writing' (exit %d): %s"
                                    % (sig.name, start, delay, code, q))
                if code >= 0 and code != 0:
                    problems.append("%s at %g s: exit %d" % (sig.name, delay, code))
    if hits == 0:
        problems.append("no run was ended while writing: the check proved nothing")
    if problems:
        sys.exit("\n".join(problems))
    print("%d runs ended by a signal, %d of them while writing: every output whole or absent" % (kills, hits))


if __name__ == "__main__":
    main()
