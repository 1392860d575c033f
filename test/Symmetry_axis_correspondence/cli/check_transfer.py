#!/usr/bin/env python3
"""Generates the inputs of the `symaxis transfer` test and checks its outputs as a user would
read them (numpy.loadtxt on the .txt files, the PLY and OBJ files as text).

usage: check_transfer.py generate DIR
       check_transfer.py check DIR KIND DIRECTION MAP OUTPUT

generate writes in DIR:
  a.off       an ellipsoid (a subdivided octahedron stretched along x), with one extra point that
              no face uses (the last one, next to vertex 0)
  b.off       a smoothly deformed copy of it with the vertex ids permuted, the faces shuffled and
              their corners rotated, and one duplicated point (the last one, a copy of another,
              used by some faces instead of it: the reader merges them)
  a_uv.obj    a.off as an OBJ with texture coordinates through "f v/vt" corners (vt listed in
              reverse order); b_uv.obj b.off as an OBJ with one vt per v and plain "f v" faces
  map_perm.txt      the known map from a to b, one vertex of b per line (the BIM form)
  map_interior.txt  a map from a to b in the 5-column form whose images lie inside faces of b
  labels_a.txt, labels_b.txt    a label per file vertex: the third along x (labels 1, 6, 11)
  scalars_a.txt, scalars_b.txt  a smooth function per file vertex
  scalars_short.txt, scalars_long.txt   scalars_a.txt without its last two values, with one more
  labels_float.txt              labels_a.txt with one value 1.5
  seam.obj    a_uv.obj whose first vertex has two different texture coordinates
  known.npz   the arrays the checks compare with

check compares OUTPUT (a PLY or OBJ written by symaxis transfer, with the .txt beside it for
labels and scalars) with the values the known map gives: KIND labels|scalars|colors|uv,
DIRECTION push (data of a onto b) or pull (data of b onto a), MAP perm or interior.

Exit status: 0 when the output is right, 1 when it is not (each problem printed), 2 on a bad
command line, 77 when numpy is missing.
"""

import os
import sys

try:
    import numpy
except ImportError:
    print("skipped: numpy is not installed (Debian: python3-numpy)")
    sys.exit(77)

TOLERANCE = 1e-6
LABEL_VALUES = numpy.array([1, 6, 11])
INTERIOR_WEIGHTS = (0.6, 0.25, 0.15)  # the image's own vertex first, then the face's next corners


# --- generation ------------------------------------------------------------------------------

def ellipsoid(levels):
    """Vertices and outward triangles of an octahedron subdivided `levels` times, on the unit
    sphere, stretched to 3 x 1 x 1."""
    points = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    faces = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    points = [numpy.array(p, dtype=float) for p in points]
    for _ in range(levels):
        middle = {}

        def mid(i, j):
            key = (min(i, j), max(i, j))
            if key not in middle:
                m = points[i] + points[j]
                points.append(m / numpy.linalg.norm(m))
                middle[key] = len(points) - 1
            return middle[key]

        new_faces = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            new_faces += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        faces = new_faces
    p = numpy.array(points) * numpy.array([3.0, 1.0, 1.0])
    return p, numpy.array(faces)


def deform(p):
    """A smooth, orientation-preserving deformation."""
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    return numpy.stack([x + 0.1 * y * y, y + 0.3 * numpy.sin(x), z * (1 + 0.2 * x / 3)], axis=1)


def thirds(x):
    t = numpy.clip(numpy.floor((x - x.min()) / (x.max() - x.min()) * 3), 0, 2).astype(int)
    return LABEL_VALUES[t]


def position_colours(p):
    """The colouring of `symaxis map`: red, green, blue by position in the bounding box, evaluated
    as it does (the same operations in the same order, halves rounded away from zero): ties such
    as 127.5 at the middle of the box must round alike."""
    lo, hi = p.min(axis=0), p.max(axis=0)
    x = 255.0 * ((p - lo) / (hi - lo))
    return numpy.where(x - numpy.floor(x) >= 0.5, numpy.ceil(x), numpy.floor(x))


def write_off(path, points, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        for q in points:
            f.write("%.17g %.17g %.17g\n" % tuple(q))
        for t in faces:
            f.write("3 %d %d %d\n" % tuple(t))


def write_values(path, values, fmt):
    with open(path, "w") as f:
        f.write("# one value per file vertex\n")
        for k, v in enumerate(values):
            f.write((fmt % v) + ("\n" if k % 3 == 2 else " "))  # several values on a line too
        f.write("\n")


def generate(d):
    os.makedirs(d, exist_ok=True)
    rng = numpy.random.default_rng(7)
    pa, faces_a = ellipsoid(3)
    n = len(pa)
    # a: an extra point no face uses, next to vertex 0 (inside the bounding box)
    file_a = numpy.vstack([pa, 0.99 * pa[0]])
    write_off(os.path.join(d, "a.off"), file_a, faces_a)

    # b: vertex i of a is vertex perm[i] of b; a duplicate of b's vertex `orig` at the end
    perm = rng.permutation(n)
    pb = numpy.empty_like(pa)
    pb[perm] = deform(pa)
    faces_b = perm[faces_a]
    faces_b = faces_b[rng.permutation(len(faces_b))]
    for k in range(len(faces_b)):
        faces_b[k] = numpy.roll(faces_b[k], k % 3)  # the same orientation, another first corner
    orig = perm[5]
    dup = n
    using = numpy.nonzero((faces_b == orig).any(axis=1))[0]
    for k in using[::2]:
        faces_b[k][faces_b[k] == orig] = dup
    file_b = numpy.vstack([pb, pb[orig]])
    write_off(os.path.join(d, "b.off"), file_b, faces_b)
    canon_b = numpy.arange(n + 1)
    canon_b[dup] = orig  # the file vertex whose value the merged vertex keeps

    # the known map: a's file vertex i -> b's file vertex perm[i]; the extra point: anything
    map_perm = numpy.append(perm, perm[0])
    with open(os.path.join(d, "map_perm.txt"), "w") as f:
        f.write("".join("%d\n" % t for t in map_perm))
    # a map into faces of b: the first face (file order) at perm[i], weights INTERIOR_WEIGHTS
    # from perm[i] on in the face's corner order
    corners = numpy.zeros((n + 1, 3), dtype=int)
    with open(os.path.join(d, "map_interior.txt"), "w") as f:
        for i in range(n + 1):
            t = map_perm[i]
            fi = int(numpy.nonzero((canon_b[faces_b] == t).any(axis=1))[0][0])
            face = list(faces_b[fi])
            c = [k for k in range(3) if canon_b[face[k]] == t][0]
            w = [0.0, 0.0, 0.0]
            for k in range(3):
                w[(c + k) % 3] = INTERIOR_WEIGHTS[k]
                corners[i, k] = canon_b[face[(c + k) % 3]]
            f.write("%d %d %.17g %.17g %.17g\n" % (t, fi, w[0], w[1], w[2]))

    labels_a, labels_b = thirds(file_a[:, 0]), thirds(file_b[:, 0])
    scalars_a = numpy.sin(file_a[:, 0]) + numpy.cos(2 * file_a[:, 1]) + file_a[:, 2] ** 2
    scalars_b = file_b[:, 0] * file_b[:, 1] + file_b[:, 2]
    uv_a = numpy.stack([(file_a[:, 0] + 3) / 6, (file_a[:, 1] + 1) / 2], axis=1)
    uv_b = numpy.stack([(file_b[:, 2] + 1) / 2, (file_b[:, 0] + 3) / 6], axis=1)
    write_values(os.path.join(d, "labels_a.txt"), labels_a, "%d")
    write_values(os.path.join(d, "labels_b.txt"), labels_b, "%d")
    write_values(os.path.join(d, "scalars_a.txt"), scalars_a, "%.17g")
    write_values(os.path.join(d, "scalars_b.txt"), scalars_b, "%.17g")
    write_values(os.path.join(d, "scalars_short.txt"), scalars_a[:-2], "%.17g")
    write_values(os.path.join(d, "scalars_long.txt"), numpy.append(scalars_a, 0.5), "%.17g")
    floats = labels_a.astype(float)
    floats[3] = 1.5
    write_values(os.path.join(d, "labels_float.txt"), floats, "%g")

    # a_uv.obj: vt in reverse order, named by the corners; b_uv.obj: one vt per v in order
    def write_obj(path, points, faces, uv, reverse):
        m = len(points)
        with open(path, "w") as f:
            for q in points:
                f.write("v %.17g %.17g %.17g\n" % tuple(q))
            order = range(m - 1, -1, -1) if reverse else range(m)
            for i in order:
                f.write("vt %.17g %.17g\n" % tuple(uv[i]))
            for t in faces:
                if reverse:
                    f.write("f " + " ".join("%d/%d" % (v + 1, m - v) for v in t) + "\n")
                else:
                    f.write("f %d %d %d\n" % tuple(v + 1 for v in t))

    write_obj(os.path.join(d, "a_uv.obj"), file_a, faces_a, uv_a, True)
    write_obj(os.path.join(d, "b_uv.obj"), file_b, faces_b, uv_b, False)
    with open(os.path.join(d, "a_uv.obj")) as f:
        lines = f.read().splitlines()
    # seam.obj: the first face corner of vertex 1 names another vt (that of vertex 2)
    for k, line in enumerate(lines):
        if line.startswith("f ") and " 1/" in " " + line[2:]:
            lines[k] = (" " + line[2:]).replace(" 1/%d" % len(file_a), " 1/%d" % (len(file_a) - 1), 1)
            lines[k] = "f" + lines[k]
            break
    with open(os.path.join(d, "seam.obj"), "w") as f:
        f.write("\n".join(lines) + "\n")

    numpy.savez(os.path.join(d, "known.npz"), n=n, file_a=file_a, file_b=file_b, faces_a=faces_a,
                faces_b=faces_b, map_perm=map_perm, canon_b=canon_b, corners=corners,
                labels_a=labels_a, labels_b=labels_b, scalars_a=scalars_a, scalars_b=scalars_b,
                uv_a=uv_a, uv_b=uv_b, colours_a=position_colours(pa), colours_b=position_colours(pb))
    print("generated %d + 1 vertices, %d faces in %s" % (n, len(faces_a), d))


# --- reading the outputs ---------------------------------------------------------------------

class Check_error(Exception):
    pass


def read_ply(path):
    """An ASCII PLY: the vertex properties by name (arrays) and the faces (lists)."""
    with open(path) as f:
        lines = f.read().splitlines()
    if not lines or lines[0] != "ply" or lines[1] != "format ascii 1.0":
        raise Check_error(path + ": not an ASCII PLY")
    names, elements, k = [], [], 2
    while lines[k] != "end_header":
        w = lines[k].split()
        if w[0] == "element":
            elements.append((w[1], int(w[2])))
        elif w[0] == "property" and elements[-1][0] == "vertex":
            names.append((w[-1], w[1]))
        k += 1
    counts = dict(elements)
    body = lines[k + 1:]
    nv, nf = counts.get("vertex", 0), counts.get("face", 0)
    if len(body) != nv + nf:
        raise Check_error("%s: %d lines after the header, %d vertices and %d faces announced"
                          % (path, len(body), nv, nf))
    table = numpy.array([[float(x) for x in line.split()] for line in body[:nv]])
    if table.shape != (nv, len(names)):
        raise Check_error("%s: vertex lines do not have %d properties" % (path, len(names)))
    props = {name: table[:, c] for c, (name, _) in enumerate(names)}
    props["_types"] = dict(names)
    faces = [[int(x) for x in line.split()[1:]] for line in body[nv:]]
    return props, faces


def read_obj(path):
    v, vt, faces = [], [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w or w[0].startswith("#"):
                continue
            if w[0] == "v":
                v.append([float(x) for x in w[1:4]])
            elif w[0] == "vt":
                vt.append([float(x) for x in w[1:3]])
            elif w[0] == "f":
                corners = [c.split("/") for c in w[1:]]
                if any(len(c) < 2 or c[0] != c[1] for c in corners):
                    raise Check_error(path + ": a face corner is not v/vt with vt = v: " + line.strip())
                faces.append([int(c[0]) - 1 for c in corners])
    return numpy.array(v), numpy.array(vt), faces


# --- the expected values ---------------------------------------------------------------------

def expected(known, kind, direction, map_kind):
    """The values the known map gives, per file vertex of the result's mesh."""
    n = int(known["n"])
    data = {"labels": "labels_", "scalars": "scalars_", "colors": "colours_", "uv": "uv_"}[kind]
    canon_b = known["canon_b"]
    if direction == "push":
        if map_kind != "perm":
            raise Check_error("push is checked through the known permutation only")
        src = numpy.empty(n + 1, dtype=int)
        src[known["map_perm"][:n]] = numpy.arange(n)
        src[n] = src[canon_b[n]]  # the duplicate: its merged vertex's value
        values = known[data + "a"]
        return values[src]
    values = known[data + "b"]
    if kind == "colors":  # by vertex of b's mesh: the duplicate shares its original's colour
        values = numpy.vstack([values, values[canon_b[n]]])
    rows = numpy.arange(n + 1)
    rows[n] = 0  # a's extra point takes the value of the mesh vertex nearest to it: vertex 0
    if map_kind == "perm":
        return values[canon_b[known["map_perm"][rows]]]
    corners = known["corners"][rows]
    if kind == "labels":
        return values[corners[:, 0]]  # the corner of largest weight
    w = numpy.array(INTERIOR_WEIGHTS)
    if values.ndim == 1:
        return (values[corners] * w).sum(axis=1)
    return (values[corners] * w[None, :, None]).sum(axis=1)


def check(d, kind, direction, map_kind, output):
    known = numpy.load(os.path.join(d, "known.npz"))
    points = known["file_b" if direction == "push" else "file_a"]
    faces = known["faces_b" if direction == "push" else "faces_a"]
    want = expected(known, kind, direction, map_kind)
    problems = []

    def compare(what, got, want, tolerance):
        got, want = numpy.asarray(got, dtype=float), numpy.asarray(want, dtype=float)
        if got.shape != want.shape:
            problems.append("%s: %s values, expected %s (one per file vertex)" % (what, got.shape, want.shape))
            return
        err = numpy.abs(got - want)
        if err.ndim > 1:
            err = err.max(axis=1)
        bad = numpy.nonzero(err > tolerance)[0]
        if len(bad):
            i = bad[0]
            problems.append("%s: %d of %d vertices differ from the known map's values by more than %g, "
                            "first vertex %d: %s, expected %s" % (what, len(bad), len(err), tolerance, i,
                                                                  got[i], want[i]))

    if kind == "uv":
        v, vt, out_faces = read_obj(output)
        compare(output + " v", v, points, 1e-12)
        compare(output + " vt", vt, want, TOLERANCE)
    else:
        props, out_faces = read_ply(output)
        compare(output + " x y z", numpy.stack([props["x"], props["y"], props["z"]], axis=1), points, 1e-12)
        rgb = numpy.stack([props.get(c, numpy.zeros(0)) for c in ("red", "green", "blue")], axis=1)
        if rgb.shape != (len(points), 3) or rgb.min() < 0 or rgb.max() > 255:
            problems.append(output + ": not one colour per vertex in [0, 255]")
        if kind == "colors":
            compare(output + " colours", rgb, want, 1.0)
        if kind == "labels":
            if props["_types"].get("label") != "int":
                problems.append(output + ": no 'property int label'")
            else:
                compare(output + " label", props["label"], want, 0)
                # one colour per label: equal labels, equal colours; different labels, different ones
                by_label = {}
                for lab, c in zip(props["label"], map(tuple, rgb)):
                    by_label.setdefault(lab, set()).add(c)
                if any(len(s) != 1 for s in by_label.values()) or \
                        len(set().union(*by_label.values())) != len(by_label):
                    problems.append(output + ": not one distinct colour per label")
        if kind == "scalars":
            if props["_types"].get("quality") != "float":
                problems.append(output + ": no 'property float quality'")
            else:
                compare(output + " quality", props["quality"], want, 1e-6 * max(1.0, numpy.abs(want).max()))
        if kind in ("labels", "scalars"):
            text = os.path.splitext(output)[0] + ".txt"
            if not os.path.exists(text):
                problems.append(text + ": missing")
            else:
                compare(text, numpy.loadtxt(text), want, 0 if kind == "labels" else TOLERANCE)
    # the faces: the mesh's triangles on file vertex ids (the duplicate's faces on its original)
    canon = known["canon_b"] if direction == "push" else numpy.arange(len(points))
    got = sorted(tuple(sorted(f)) for f in out_faces)
    want_faces = sorted(tuple(sorted(canon[f])) for f in faces)
    if got != want_faces:
        problems.append("%s: %d faces, not the %d triangles of the mesh on file vertex ids"
                        % (output, len(got), len(want_faces)))
    for p in problems:
        print(p)
    if problems:
        return 1
    print("%s: %s %s through the %s map: all %d vertices as expected" % (output, kind, direction, map_kind, len(points)))
    return 0


def main(argv):
    if len(argv) == 3 and argv[1] == "generate":
        generate(argv[2])
        return 0
    if len(argv) == 7 and argv[1] == "check" and argv[3] in ("labels", "scalars", "colors", "uv") \
            and argv[4] in ("push", "pull") and argv[5] in ("perm", "interior"):
        try:
            return check(argv[2], argv[3], argv[4], argv[5], argv[6])
        except (Check_error, OSError, ValueError, KeyError) as e:
            print(e)
            return 1
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
