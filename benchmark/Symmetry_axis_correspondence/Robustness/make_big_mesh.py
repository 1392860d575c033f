#!/usr/bin/env python3
"""Writes a big closed mesh for the robustness benchmark: MESH (an OFF triangle mesh) subdivided
LEVELS times by splitting every triangle into four at its edge midpoints (the surface is
unchanged, the triangle count grows 4x per level: CGAL's man.off, 35k triangles, gives 2.24M at 3).

usage: make_big_mesh.py MESH OUT.off [--levels 3]     (needs numpy)
"""
import argparse
import numpy as np


def read_off(path):
    with open(path) as f:
        tokens = [t for line in f for t in line.split("#")[0].split()]
    assert tokens[0] == "OFF", "%s: not an OFF file" % path
    nv, nf = int(tokens[1]), int(tokens[2])
    v = np.array(tokens[4:4 + 3 * nv], dtype=float).reshape(nv, 3)
    rest = np.array(tokens[4 + 3 * nv:], dtype=np.int64)
    faces, at = [], 0
    for _ in range(nf):
        n = rest[at]
        assert n == 3, "%s: only triangles are subdivided" % path
        faces.append(rest[at + 1:at + 4])
        at += n + 1
    return v, np.array(faces)


def subdivide(v, f):
    e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    edges, inverse = np.unique(e, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    mid = len(v) + inverse.reshape(3, -1).T  # midpoint ids of the edges 01, 12, 20 of each face
    v = np.vstack([v, 0.5 * (v[edges[:, 0]] + v[edges[:, 1]])])
    a, b, c = f[:, 0], f[:, 1], f[:, 2]
    ab, bc, ca = mid[:, 0], mid[:, 1], mid[:, 2]
    f = np.vstack([np.stack([a, ab, ca], 1), np.stack([ab, b, bc], 1), np.stack([ca, bc, c], 1),
                   np.stack([ab, bc, ca], 1)])
    return v, f


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("out")
    ap.add_argument("--levels", type=int, default=3)
    a = ap.parse_args()
    v, f = read_off(a.mesh)
    for _ in range(a.levels):
        v, f = subdivide(v, f)
    with open(a.out, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(v), len(f)))
        np.savetxt(out, v, fmt="%.9g")
        np.savetxt(out, np.hstack([np.full((len(f), 1), 3), f]), fmt="%d")
    print("%s: %d vertices, %d triangles" % (a.out, len(v), len(f)))


if __name__ == "__main__":
    main()
