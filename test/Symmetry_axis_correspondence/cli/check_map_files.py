#!/usr/bin/env python3
"""Reads the map.txt and summary.json files that `symaxis map` writes as a user would (numpy,
json) and checks every field against the mesh files, as the manual's page on the program
(doc/Symmetry_axis_correspondence/symaxis.txt) documents them.

usage: check_map_files.py [DIR ...] [--map MAP SOURCE TARGET ...] [--require-split-vertex TEXT]
                          [--require-binary-ply TEXT]

Each DIR is searched for map.txt files; the meshes of each are the "source" and "target" of the
summary.json beside it. --map checks MAP against the mesh files SOURCE and TARGET (and the
summary.json beside MAP when there is one). --require-split-vertex TEXT fails unless every
checked map whose path contains TEXT has rows mapped, through at least two of its fans of
faces, onto a vertex where the target file's surface is pinched (a non-manifold vertex that the
reader splits into copies): the case in which column 0 must name the file point of a copy.
The coloured PLY files beside each map.txt with a summary.json are read too (ASCII or binary);
--require-binary-ply TEXT fails unless those of the maps whose path contains TEXT are binary.

map.txt: line i for file vertex i of the source, "target_vertex face w0 w1 w2": the file vertex
of the target at the corner of largest weight, the index of the target's triangle (the file's
faces in order, polygons split in order, degenerate and duplicate triangles dropped) and the
weights of its corners in the order the file lists them. The check rebuilds the target's
triangles as the reader does, so that column 1 is checked exactly and column 0 against the
corners of that triangle; a polygon of more than four corners (split by a minimum-area
triangulation the check does not redo) leaves only the range checks.

Exit status: 0 when every file passes, 1 when one does not (each problem printed), 2 on a bad
command line, 77 when numpy is missing (the test is then reported as skipped).
"""

import json
import os
import re
import struct
import sys
from fractions import Fraction

try:
    import numpy
except ImportError:
    print("skipped: numpy is not installed (Debian: python3-numpy)")
    sys.exit(77)

TOLERANCE = 1e-6
INTEGER = re.compile(r"^[0-9]+$")


class Check_error(Exception):
    """A problem of one file, with where it is."""


# --- mesh files ------------------------------------------------------------------------------

def read_off(path):
    with open(path, "r", errors="replace") as f:
        lines = []
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                lines.append(line)
    if not lines:
        raise Check_error(path + ": empty file")
    head = lines[0].split()
    if not head[0].endswith("OFF"):
        raise Check_error(path + ": not an OFF file")
    if "BINARY" in head:
        raise Check_error(path + ": binary OFF is not read by this check")
    rest = head[1:]
    k = 1
    if not rest:
        rest = lines[1].split()
        k = 2
    nv, nf = int(rest[0]), int(rest[1])
    points = [tuple(float(x) for x in lines[k + i].split()[:3]) for i in range(nv)]
    faces = []
    for i in range(nf):
        values = lines[k + nv + i].split()
        n = int(values[0])
        faces.append([int(x) for x in values[1:1 + n]])
    return points, faces


def read_obj(path):
    points, faces = [], []
    with open(path, "r", errors="replace") as f:
        for line in f:
            values = line.split("#", 1)[0].split()
            if not values:
                continue
            if values[0] == "v":
                points.append(tuple(float(x) for x in values[1:4]))
            elif values[0] == "f":
                face = []
                for v in values[1:]:
                    i = int(v.split("/")[0])
                    face.append(i - 1 if i > 0 else len(points) + i)
                faces.append(face)
    return points, faces


PLY_TYPES = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
             "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
             "float": "f", "float32": "f", "double": "d", "float64": "d"}


def read_ply(path):
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise Check_error(path + ": not a PLY file")
    body = data[data.index(b"\n", end) + 1:]
    elements, fmt = [], None
    for line in data[:end].decode("ascii", "replace").splitlines():
        w = line.split()
        if not w:
            continue
        if w[0] == "format":
            fmt = w[1]
        elif w[0] == "element":
            elements.append((w[1], int(w[2]), []))
        elif w[0] == "property":
            if w[1] == "list":
                elements[-1][2].append((w[4], PLY_TYPES[w[2]], PLY_TYPES[w[3]]))
            else:
                elements[-1][2].append((w[2], None, PLY_TYPES[w[1]]))
    points, faces, colours, scalars = [], [], [], []
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise Check_error(path + ": unknown PLY format %r" % fmt)
    if fmt == "ascii":
        tokens = body.split()
        pos = 0

        def value(t):
            nonlocal pos
            pos += 1
            return float(tokens[pos - 1]) if t in "fd" else int(tokens[pos - 1])
    else:
        order = "<" if fmt == "binary_little_endian" else ">"
        pos = 0

        def value(t):
            nonlocal pos
            size = struct.calcsize(t)
            pos += size
            return struct.unpack_from(order + t, body, pos - size)[0]
    for name, count, properties in elements:
        for _ in range(count):
            record = {}
            for pname, count_type, t in properties:
                if count_type is None:
                    record[pname] = value(t)
                else:
                    record[pname] = [value(t) for _ in range(value(count_type))]
            if name == "vertex":
                points.append((float(record["x"]), float(record["y"]), float(record["z"])))
                if "red" in record:
                    colours.append((record["red"], record["green"], record["blue"]))
                if "quality" in record:
                    scalars.append(record["quality"])
            elif name == "face":
                faces.append(record.get("vertex_indices", record.get("vertex_index")))
    if fmt == "ascii" and pos != len(tokens):
        raise Check_error(path + ": %d values after the last element" % (len(tokens) - pos))
    if fmt != "ascii" and pos != len(body):
        raise Check_error(path + ": %d bytes after the last element" % (len(body) - pos))
    read_ply.last = {"format": fmt, "colours": colours, "quality": scalars}
    return points, faces


def read_mesh(path):
    ext = os.path.splitext(path)[1].lower()
    readers = {".off": read_off, ".obj": read_obj, ".ply": read_ply}
    if ext not in readers:
        raise Check_error(path + ": the check reads OFF, OBJ and PLY files only")
    try:
        return readers[ext](path)
    except (OSError, ValueError, IndexError, KeyError, struct.error) as e:
        raise Check_error(path + ": cannot read the mesh (" + str(e) + ")")


def collinear(p, q, r):
    p, q, r = ([Fraction(x) for x in v] for v in (p, q, r))
    u = [q[k] - p[k] for k in range(3)]
    v = [r[k] - p[k] for k in range(3)]
    return (u[1] * v[2] - u[2] * v[1] == 0 and u[2] * v[0] - u[0] * v[2] == 0
            and u[0] * v[1] - u[1] * v[0] == 0)


def squared_distance(p, q):
    return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 + (p[2] - q[2]) ** 2


class Target:
    """A target mesh file: its points, and the triangles of the mesh that the reader builds from
    it (file corner ids), each face's corners in the order the file lists them, or None for a
    triangle of a polygon of more than four corners."""

    def __init__(self, path):
        self.path = path
        self.points, self.polygons = read_mesh(path)
        self.build_triangles()

    def build_triangles(self):
        points = self.points
        raw = []  # (corners or None, polygon)
        self.exact = True
        for polygon in self.polygons:
            p = []
            for m in polygon:
                if not p or points[p[-1]] != points[m]:
                    p.append(m)
            while len(p) > 1 and points[p[0]] == points[p[-1]]:
                p.pop()
            if len(p) < 3:
                continue
            if len(p) == 3:
                raw.append(((p[0], p[1], p[2]), p))
            elif len(p) == 4:
                if squared_distance(points[p[0]], points[p[2]]) <= squared_distance(points[p[1]], points[p[3]]):
                    raw += [((p[0], p[1], p[2]), p), ((p[0], p[2], p[3]), p)]
                else:
                    raw += [((p[0], p[1], p[3]), p), ((p[1], p[2], p[3]), p)]
            else:
                self.exact = False
                raw += [(None, p)] * (len(p) - 2)
        # points of equal coordinates merged when on a boundary edge or used by no face
        mergeable = [True] * len(points)
        edges = {}
        for corners, p in raw:
            if corners is None:
                continue
            for k in range(3):
                a, b = corners[k], corners[(k + 1) % 3]
                key = (min(a, b), max(a, b))
                edges[key] = edges.get(key, 0) + 1
        for corners, p in raw:
            for i in (corners or p):
                mergeable[i] = False
        for (a, b), n in edges.items():
            if n == 1:
                mergeable[a] = mergeable[b] = True
        seen, point_map, self.file_point = {}, [0] * len(points), []
        for i, x in enumerate(points):
            if mergeable[i] and x in seen:
                point_map[i] = seen[x]
                continue
            if mergeable[i]:
                seen[x] = len(self.file_point)
            point_map[i] = len(self.file_point)
            self.file_point.append(i)
        self.same_point = point_map  # file id -> cleaned id: equal for merged file points
        # degenerate and duplicate triangles dropped (exactly so only when every corner is known)
        self.triangles, unique = [], set()
        for corners, p in raw:
            if corners is None:
                self.triangles.append(None)
                continue
            t = tuple(point_map[i] for i in corners)
            if len(set(t)) < 3 or collinear(*(points[self.file_point[c]] for c in t)):
                continue
            key = tuple(sorted(t))
            if key in unique:
                continue
            unique.add(key)
            self.triangles.append(tuple(self.file_point[c] for c in t))
        if not self.exact:  # the later face ids are not known either: a count only
            self.triangles = [None] * len(self.triangles)
        self.pinched = self.pinched_vertices()

    def pinched_vertices(self):
        """file vertex -> fan index of each of its triangles, for the vertices whose triangles
        form more than one fan (edge-connected around the vertex)."""
        around = {}
        for f, t in enumerate(self.triangles):
            if t is None:
                continue
            for v in t:
                around.setdefault(v, []).append(f)
        result = {}
        for v, fs in around.items():
            fan = {f: f for f in fs}

            def root(f):
                while fan[f] != f:
                    fan[f] = fan[fan[f]]
                    f = fan[f]
                return f
            by_edge = {}
            for f in fs:
                for u in self.triangles[f]:
                    if u != v:
                        by_edge.setdefault(u, []).append(f)
            for group in by_edge.values():
                for f in group[1:]:
                    fan[root(f)] = root(group[0])
            roots = {f: root(f) for f in fs}
            if len(set(roots.values())) > 1:
                result[v] = roots
        return result


# --- map.txt ---------------------------------------------------------------------------------

def check_map(map_path, source_points, target, problems, split_coverage):
    name = map_path
    try:
        data = numpy.loadtxt(map_path, ndmin=2)
        text = numpy.loadtxt(map_path, dtype=str, ndmin=2)
    except ValueError as e:
        problems.append(name + ": numpy.loadtxt cannot read it: " + str(e))
        return
    n_source, n_target = len(source_points), len(target.points)
    if data.shape[0] != n_source:
        problems.append("%s: %d rows, the source file has %d vertices" % (name, data.shape[0], n_source))
    if data.shape[1] != 5:
        problems.append("%s: %d columns, expected 5" % (name, data.shape[1]))
        return
    weights = data[:, 2:5]
    n_faces = len(target.triangles)
    fans = {}
    for i in range(data.shape[0]):
        line = "%s: line %d" % (name, i + 1)
        row_problems = []
        ids = []
        for c, what, bound in ((0, "a vertex of the target", n_target), (1, "a face of the target", n_faces)):
            token = text[i, c]
            if not INTEGER.match(token) or not float(token) < bound:
                row_problems.append("column %d %s is not %s (0 to %d)" % (c, token, what, bound - 1))
            ids.append(int(token) if INTEGER.match(token) else None)
        w = weights[i]
        if not numpy.all(numpy.isfinite(w)):
            row_problems.append("weights %s are not finite" % " ".join(text[i, 2:5]))
        elif numpy.any(w < -TOLERANCE) or numpy.any(w > 1 + TOLERANCE) or abs(w.sum() - 1) > TOLERANCE:
            row_problems.append("weights %s are not in [0, 1] summing to 1" % " ".join(text[i, 2:5]))
        if not row_problems and target.triangles[ids[1]] is not None:
            corners = target.triangles[ids[1]]
            # the corner of largest weight (any of equal printed weights), as a file id: a merged
            # duplicate point has the first one's id, a split copy its original's
            largest = [corners[k] for k in range(3) if w[k] == w.max()]
            if ids[0] not in largest:
                where = ("corner %d of it" % corners.index(ids[0]) if ids[0] in corners
                         else "not one of its corners %s" % list(corners))
                row_problems.append("column 0 %d is %s, not the corner of largest weight of face %d (%s)"
                                    % (ids[0], where, ids[1], " or ".join(str(x) for x in largest)))
            elif ids[0] in target.pinched:
                fans.setdefault(ids[0], set()).add(target.pinched[ids[0]][ids[1]])
        for p in row_problems:
            problems.append(line + ": " + p)
    split_coverage[map_path] = max((len(s) for s in fans.values()), default=0)
    if not target.exact:
        print("note: %s: the target has polygons of more than 4 corners: column 1 is checked against an "
              "upper bound of its triangles and column 0 against the vertex count only" % name)


# --- summary.json ----------------------------------------------------------------------------

def is_id(x, bound):
    return isinstance(x, int) and not isinstance(x, bool) and 0 <= x < bound


def is_fraction(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and 0 <= x <= 1


def check_coloured_meshes(directory, source, target, problems, binary):
    """The coloured PLY files beside a map.txt (A.colored.ply, B.colored.ply, map.ply, axes.ply;
    A.source.colored.ply and A.target.colored.ply when both meshes have one name): each read as
    a PLY (ASCII or binary), a colour in [0, 255] per vertex, every face a triangle of its
    vertices; the coloured meshes have the vertices of their file, the side-by-side ones both
    (when the reader neither merges nor splits points of either file: otherwise the counts are
    not checked). With `binary`, each must be a binary PLY (symaxis map --binary)."""
    stem = lambda f: os.path.splitext(os.path.basename(f.path))[0]
    same = stem(source) == stem(target)
    exact = all(not t.pinched and len(t.file_point) == len(t.points) for t in (source, target))
    n_source, n_target = len(source.points), len(target.points)
    coloured_source = stem(source) + (".source" if same else "") + ".colored.ply"
    expected = {coloured_source: n_source,
                stem(target) + (".target" if same else "") + ".colored.ply": n_target,
                "map.ply": n_source + n_target, "quality.ply": n_source}
    quality_files = (coloured_source, "quality.ply")
    # vertex_quality.txt: one reliability in [0, 1] per file vertex of the source
    vertex_quality = None
    try:
        vertex_quality = numpy.loadtxt(os.path.join(directory, "vertex_quality.txt"), dtype=float, ndmin=1)
    except (OSError, ValueError) as e:
        problems.append("%s: cannot read vertex_quality.txt (%s)" % (directory, e))
    if vertex_quality is not None and (vertex_quality.shape != (n_source,) or
                                       not numpy.all((vertex_quality >= 0) & (vertex_quality <= 1))):
        problems.append("%s: vertex_quality.txt is not one value in [0, 1] per file vertex of the source (%d)"
                        % (directory, n_source))
        vertex_quality = None
    if os.path.exists(os.path.join(directory, "axes.ply")):
        expected["axes.ply"] = n_source + n_target
    for name, n in sorted(expected.items()):
        path = os.path.join(directory, name)
        try:
            points, faces = read_ply(path)
        except (OSError, ValueError, IndexError, KeyError, struct.error, Check_error) as e:
            problems.append("%s: cannot read it as a PLY file (%s)" % (path, e))
            continue
        info = read_ply.last
        if binary and info["format"] == "ascii":
            problems.append(path + ": an ASCII PLY, --binary asked for a binary one")
        if exact and len(points) != n:
            problems.append("%s: %d vertices, expected %d" % (path, len(points), n))
        c = numpy.array(info["colours"], dtype=numpy.int64).reshape(-1, 3)
        if c.shape[0] != len(points) or (c.size and (c.min() < 0 or c.max() > 255)):
            problems.append("%s: not one colour in [0, 255] per vertex" % path)
        if not numpy.all(numpy.isfinite(numpy.array(points, dtype=float))):
            problems.append(path + ": a coordinate is not finite")
        bad = [f for f in faces if len(f) != 3 or min(f) < 0 or max(f) >= len(points)]
        if bad or not faces:
            problems.append("%s: %d faces are not triangles of its vertices (of %d)" % (path, len(bad), len(faces)))
        if name in quality_files:
            q = numpy.array(info["quality"], dtype=float)
            if q.shape[0] != len(points) or not numpy.all((q >= 0) & (q <= 1)):
                problems.append("%s: not one quality in [0, 1] per vertex" % path)
            elif exact and vertex_quality is not None and q.shape == vertex_quality.shape and \
                    numpy.abs(q - vertex_quality).max() > 1e-5:
                problems.append("%s: the quality per vertex differs from vertex_quality.txt" % path)


def check_summary(path, n_source, n_target, problems):
    try:
        with open(path) as f:
            js = json.load(f)
    except (OSError, ValueError) as e:
        problems.append(path + ": not JSON: " + str(e))
        return

    def fail(what):
        problems.append(path + ": " + what)

    for field, n in (("source_vertices", n_source), ("target_vertices", n_target)):
        if js.get(field) != n:
            fail("%s is %r, the file has %d" % (field, js.get(field), n))
    if js.get("method") not in ("symaxis", "bim"):
        fail("method is %r" % js.get("method"))
    for k, pair in enumerate(js.get("feature_correspondences", [])):
        if not (is_id(pair.get("source"), n_source) and is_id(pair.get("target"), n_target)):
            fail("feature_correspondences[%d] = %r is not a source and a target vertex" % (k, pair))
    if "feature_correspondences" in js and js.get("number_of_feature_correspondences") != len(js["feature_correspondences"]):
        fail("number_of_feature_correspondences is not the number of feature_correspondences")
    for k, pair in enumerate(js.get("axis_correspondences", [])):
        if not (isinstance(pair, list) and len(pair) == 2 and is_id(pair[0], n_source) and is_id(pair[1], n_target)):
            fail("axis_correspondences[%d] = %r is not a source and a target vertex" % (k, pair))
    for k, b in enumerate(js.get("blended", [])):
        s, t = b.get("source"), b.get("target")
        if not (isinstance(s, list) and len(s) == 3 and all(is_id(x, n_source) for x in s)
                and isinstance(t, list) and len(t) == 3 and all(is_id(x, n_target) for x in t)):
            fail("blended[%d] = %r does not hold 3 source and 3 target vertices" % (k, b))
        if not is_fraction(b.get("confidence")):
            fail("blended[%d] has confidence %r, not in [0, 1]" % (k, b.get("confidence")))
    for field in ("confidence", "symmetry_axis_confidence", "bim_confidence", "mean_confidence"):
        if field in js and not (is_fraction(js[field]) or (field == "bim_confidence" and js[field] is None)):
            fail("%s is %r, not in [0, 1]" % (field, js[field]))
    if "confidence" not in js:
        fail("no confidence")
    q = js.get("quality")
    if not isinstance(q, dict):
        fail("no quality object")
        return
    if q.get("verdict") not in ("good", "doubtful", "failed"):
        fail("quality.verdict is %r" % q.get("verdict"))
    reasons = q.get("reasons")
    if not isinstance(reasons, list) or not all(isinstance(r, str) and r for r in reasons):
        fail("quality.reasons is not a list of sentences")
    elif (q.get("verdict") == "good") != (not reasons):
        fail("quality.verdict %r with %d reasons" % (q.get("verdict"), len(reasons)))
    for field in ("score", "coverage", "flipped_fraction"):
        if not is_fraction(q.get(field)):
            fail("quality.%s is %r, not in [0, 1]" % (field, q.get(field)))
    for field in ("distortion", "maximum_area_ratio"):
        if not (isinstance(q.get(field), (int, float)) and q[field] >= 0):
            fail("quality.%s is %r, not a number >= 0" % (field, q.get(field)))


# --- driver ----------------------------------------------------------------------------------

def main(argv):
    dirs, maps, require, binary = [], [], [], []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--map" and i + 3 < len(argv):
            maps.append((argv[i + 1], argv[i + 2], argv[i + 3], None))
            i += 4
        elif a == "--require-split-vertex" and i + 1 < len(argv):
            require.append(argv[i + 1])
            i += 2
        elif a == "--require-binary-ply" and i + 1 < len(argv):
            binary.append(argv[i + 1])
            i += 2
        elif a.startswith("--"):
            print(__doc__.split("\n\n")[1], file=sys.stderr)
            return 2
        else:
            dirs.append(a)
            i += 1
    if not dirs and not maps:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    problems = []
    for d in dirs:
        found = []
        for root, _, files in os.walk(d):
            if "map.txt" in files:
                found.append(os.path.join(root, "map.txt"))
        if not found:
            problems.append(d + ": no map.txt under it")
        for m in sorted(found):
            summary = os.path.join(os.path.dirname(m), "summary.json")
            try:
                with open(summary) as f:
                    js = json.load(f)
                maps.append((m, js["source"], js["target"], summary))
            except (OSError, ValueError, KeyError) as e:
                problems.append("%s: no summary.json naming its meshes beside it (%s)" % (m, e))
    meshes = {}
    coverage = {}
    for m, source, target, summary in maps:
        try:
            if source not in meshes:
                meshes[source] = read_mesh(source)[0]
            if ("target", target) not in meshes:
                meshes[("target", target)] = Target(target)
        except Check_error as e:
            problems.append("%s: %s" % (m, e))
            continue
        before = len(problems)
        check_map(m, meshes[source], meshes[("target", target)], problems, coverage)
        if summary is None and os.path.exists(os.path.join(os.path.dirname(m), "summary.json")):
            summary = os.path.join(os.path.dirname(m), "summary.json")
        if summary is not None:
            check_summary(summary, len(meshes[source]), len(meshes[("target", target)].points), problems)
            if any(os.path.exists(os.path.join(os.path.dirname(m), f)) for f in ("map.ply",)):
                try:
                    if ("target", source) not in meshes:
                        meshes[("target", source)] = Target(source)
                    check_coloured_meshes(os.path.dirname(m), meshes[("target", source)],
                                          meshes[("target", target)], problems,
                                          any(text in m for text in binary))
                except Check_error as e:
                    problems.append("%s: %s" % (m, e))
            elif any(text in m for text in binary):
                problems.append(m + ": no map.ply beside it")
        print("%s: %s (%d rows, target %s)" % (m, "ok" if len(problems) == before else "FAILED",
                                               len(meshes[source]), target))
    for text in require:
        chosen = [m for m in coverage if text in m]
        if not chosen:
            problems.append("--require-split-vertex %s: no checked map.txt has it in its path" % text)
        for m in chosen:
            if coverage[m] < 2:
                problems.append("%s: no row maps through two fans onto a pinched vertex of the target "
                                "(a vertex the reader splits)" % m)
    shown = problems[:50]
    for p in shown:
        print("error: " + p)
    if len(problems) > len(shown):
        print("error: ... and %d more" % (len(problems) - len(shown)))
    print("%d map.txt checked, %s" % (len(maps), "all pass" if not problems else "%d problems" % len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
