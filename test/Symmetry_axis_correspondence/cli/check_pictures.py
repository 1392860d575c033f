#!/usr/bin/env python3
"""The pictures of `symaxis ... --png`, read back pixel by pixel (PNG decoded with zlib and numpy).

usage: check_pictures.py SYMAXIS WORK_DIR [CGAL_DATA_TARBALL]

1. `symaxis axes` on a generated body, mirror-symmetric about z = 0 only and flattest along z
   (so that the old view, along the least extent, looks at the symmetry plane face-on and shows
   the axis as the silhouette): NAME.symmetry.png must show the axis colour (magenta) over at
   least MIN_AXIS_PIXELS pixels, and a label at the top; the same PLY drawn by `symaxis render`
   (the old view) must show fewer, or the body no longer tells the two views apart.
2. `symaxis map` camel -> cow (CGAL's data): axes.png must show the axis tube in each quadrant
   (camel and cow, from above and from below) and the colours of the feature pairs' spheres;
   map.png must carry a caption.

Prints "skipped: ..." and exits 0 when f3d, or xvfb-run without a display, or numpy is missing.
"""
import json
import os
import shutil
import struct
import subprocess
import sys
import tarfile
import zlib

try:
    import numpy as np
except ImportError:
    print("skipped: no numpy for", sys.executable)
    sys.exit(0)

BACKGROUND = 51  # f3d's background, 0.2 grey
MIN_AXIS_PIXELS = 1500  # of the axis colour in a 600x400 picture of the body
MIN_QUADRANT_PIXELS = 400  # of the tube colour in each quadrant of the 1200x800 axes.png
MIN_LABEL_PIXELS = 300  # white text pixels at the top of a labelled picture
# the palette of the feature pairs (command_map.h) and their hues
PALETTE = [(230, 25, 75), (60, 180, 75), (255, 225, 25), (0, 130, 200), (245, 130, 48), (145, 30, 180)]
failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def read_png(path):
    """The RGB pixels of an 8-bit RGB or RGBA, non-interlaced PNG, as an (h, w, 3) array."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + " is not a PNG file")
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise ValueError(path + ": not an 8-bit RGB(A) non-interlaced PNG")
            ch = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    stride = w * ch
    out = bytearray(h * stride)
    prev = bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)]
        cur = bytearray(line)
        if f == 1:
            for x in range(ch, stride):
                cur[x] = (cur[x] + cur[x - ch]) & 255
        elif f == 2:
            cur = bytearray((a + b) & 255 for a, b in zip(line, prev))
        elif f == 3:
            for x in range(stride):
                cur[x] = (cur[x] + (((cur[x - ch] if x >= ch else 0) + prev[x]) >> 1)) & 255
        elif f == 4:
            for x in range(stride):
                a = cur[x - ch] if x >= ch else 0
                b, c = prev[x], (prev[x - ch] if x >= ch else 0)
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                cur[x] = (cur[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out[y * stride:(y + 1) * stride] = cur
        prev = cur
    return np.frombuffer(bytes(out), np.uint8).reshape(h, w, ch)[:, :, :3].astype(np.int32)


def hue_mask(im, hue, tolerance=14, saturation=0.3, value=50):
    """Pixels of hue `hue` (degrees) within `tolerance`, saturated and bright enough."""
    r, g, b = im[..., 0], im[..., 1], im[..., 2]
    mx, mn = im.max(axis=2), im.min(axis=2)
    d = np.maximum(mx - mn, 1)
    h = np.where(mx == r, (60 * (g - b) / d) % 360, np.where(mx == g, 60 * (b - r) / d + 120, 60 * (r - g) / d + 240))
    near = np.abs((h - hue + 180) % 360 - 180) <= tolerance
    return near & (mx >= value) & ((mx - mn) >= saturation * mx)


def hue_of(rgb):
    r, g, b = rgb
    mx, mn = max(rgb), min(rgb)
    if mx == r:
        return (60 * (g - b) / (mx - mn)) % 360
    if mx == g:
        return 60 * (b - r) / (mx - mn) + 120
    return 60 * (r - g) / (mx - mn) + 240


def axis_mask(im):
    """The tube's magenta: red and blue alike, little green (the ramp and the palette are not)."""
    r, g, b = im[..., 0], im[..., 1], im[..., 2]
    return (r >= 60) & (b >= 60) & (g * 2 < np.minimum(r, b)) & (np.abs(r - b) * 6 < np.maximum(r, b))


def text_rows(im):
    """The number of rows of the label at the top: up to the first band of 12 empty rows."""
    busy = (np.abs(im - BACKGROUND).max(axis=2) > 12).any(axis=1)
    first = int(np.argmax(busy)) if busy.any() else 0
    if first > im.shape[0] // 20:  # nothing at the very top: no label
        return 0
    empty = 0
    for y in range(first, im.shape[0]):
        empty = 0 if busy[y] else empty + 1
        if empty >= 12:
            return y - 11
    return first


def label_pixels(im):
    """White text pixels in the top tenth of the picture."""
    top = im[: max(1, im.shape[0] // 10)]
    return int((top.min(axis=2) > 200).sum())


def run(args, what):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        print(p.stdout)
        fail("%s: exit code %d" % (what, p.returncode))
        sys.exit(1)
    return p.stdout


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    return struct.unpack(">II", head[16:24])


def icosphere(level):
    g = (1 + 5 ** 0.5) / 2
    p = [(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0), (0, -1, g), (0, 1, g), (0, -1, -g), (0, 1, -g),
         (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)]
    p = [np.array(q, float) / np.linalg.norm(q) for q in p]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
             (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(level):
        middle, finer = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                q = p[a] + p[b]
                p.append(q / np.linalg.norm(q))
                middle[key] = len(p) - 1
            return middle[key]
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            finer += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        faces = finer
    return np.array(p), faces


def write_body(path):
    """An ellipsoid 4.8 x 2 x 1.2 with bumps: a head and a tail on the plane z = 0 and a pair of
    bumps mirrored across it, so that z = 0 is its only symmetry plane and z its least extent."""
    d, faces = icosphere(4)  # the icosahedron's tessellation is mirror-symmetric about z = 0

    def bump(centre, width, height):
        c = np.array(centre, float) / np.linalg.norm(centre)
        return height * np.exp(-((d - c) ** 2).sum(axis=1) / width)
    s = 1 + bump((0.8, 0.6, 0), 0.08, 0.45) + bump((-0.9, -0.4, 0), 0.05, 0.3)
    for z in (0.6, -0.6):
        s += bump((0.3, -0.6, z), 0.04, 0.25)
    points = d * np.array([2.0, 1.0, 0.6]) * s[:, None]
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        for q in points:
            out.write("%.9f %.9f %.9f\n" % tuple(q))
        for f in faces:
            out.write("3 %d %d %d\n" % f)


def check_body(symaxis, work):
    body = os.path.join(work, "body.off")
    write_body(body)
    out_dir = os.path.join(work, "body")
    log = run([symaxis, "axes", body, "--out", out_dir, "--png", "--size", "600x400"], "symaxis axes --png")
    png = os.path.join(out_dir, "body.symmetry.png")
    if "drew " + png not in log or not os.path.exists(png):
        fail("symaxis axes --png drew no " + png)
        return
    if png_size(png) != (600, 400):
        fail("%s is %dx%d, not 600x400" % ((png,) + png_size(png)))
    im = read_png(png)
    axis = int(axis_mask(im).sum())
    print("axis pixels in %s: %d (at least %d)" % (png, axis, MIN_AXIS_PIXELS))
    if axis < MIN_AXIS_PIXELS:
        fail("%s shows the axis over %d pixels, fewer than %d: not seen from the symmetry plane"
             % (png, axis, MIN_AXIS_PIXELS))
    if label_pixels(im) < MIN_LABEL_PIXELS:
        fail(png + " has no label at the top")
    # the old picture: the PLY drawn along its least extent, the symmetry plane face-on
    side = os.path.join(out_dir, "side_view.png")
    run([symaxis, "render", os.path.join(out_dir, "body.symmetry.ply"), side, "--size", "600x400"], "symaxis render")
    old = int(axis_mask(read_png(side)).sum())
    print("axis pixels in the view along the least extent (%s): %d" % (side, old))
    if old >= MIN_AXIS_PIXELS:
        fail("the view along the least extent shows the axis over %d pixels too: the body no longer tells "
             "the views apart (make it flatter across its symmetry plane)" % old)


def check_camel_cow(symaxis, work, tarball):
    data = os.path.join(work, "data", "meshes")
    if not all(os.path.exists(os.path.join(data, m)) for m in ("camel.off", "cow.off")):
        with tarfile.open(tarball) as t:
            for m in ("camel.off", "cow.off"):
                t.extract("data/meshes/" + m, work)
    out_dir = os.path.join(work, "camel_cow")
    run([symaxis, "map", os.path.join(data, "camel.off"), os.path.join(data, "cow.off"), "--out", out_dir,
         "--vertices", "3000", "--png", "--quiet"], "symaxis map --png")
    for name in ("axes.png", "map.png"):
        if not os.path.exists(os.path.join(out_dir, name)):
            fail("symaxis map --png drew no " + name)
            return
    im = read_png(os.path.join(out_dir, "axes.png"))
    h, w = im.shape[:2]
    # the quadrants: split at the middle column, and at the emptiest row of the middle half of the
    # meshes (below the label)
    top = text_rows(im)
    busy = (np.abs(im[top:] - BACKGROUND).max(axis=2) > 12)
    rows = np.nonzero(busy.any(axis=1))[0]
    if len(rows) == 0:
        fail("axes.png shows nothing below its label")
        return
    lo, hi = rows[0], rows[-1]
    middle = np.arange(lo + (hi - lo) // 4, hi - (hi - lo) // 4 + 1)
    split = top + int(middle[np.argmin(busy[middle].sum(axis=1))])
    tube = axis_mask(im)
    for name, part in (("top left (camel from above)", tube[:split, : w // 2]),
                       ("top right (camel from below)", tube[:split, w // 2:]),
                       ("bottom left (cow from above)", tube[split:, : w // 2]),
                       ("bottom right (cow from below)", tube[split:, w // 2:])):
        n = int(part.sum())
        print("tube pixels in the %s quadrant of axes.png: %d (at least %d)" % (name, n, MIN_QUADRANT_PIXELS))
        if n < MIN_QUADRANT_PIXELS:
            fail("axes.png: the %s quadrant shows %d tube pixels, fewer than %d" % (name, n, MIN_QUADRANT_PIXELS))
    # the spheres of the feature pairs, in the palette's colours (purple is left out: shaded, it
    # is too near the tube's magenta to tell apart)
    with open(os.path.join(out_dir, "summary.json")) as f:
        pairs = json.load(f)["number_of_feature_correspondences"]
    for colour in PALETTE[: min(pairs, len(PALETTE) - 1)]:
        n = int(hue_mask(im, hue_of(colour)).sum())
        print("pixels of the feature colour %s in axes.png: %d" % (colour, n))
        if n < 15:
            fail("axes.png shows no sphere of the feature colour %s (%d pixels)" % (colour, n))
    if pairs == 0:
        fail("camel -> cow gave no feature pairs to draw")
    if label_pixels(im) < MIN_LABEL_PIXELS:
        fail("axes.png has no label at the top")
    if label_pixels(read_png(os.path.join(out_dir, "map.png"))) < MIN_LABEL_PIXELS:
        fail("map.png has no caption at the top")


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 1
    symaxis, work = sys.argv[1], sys.argv[2]
    tarball = sys.argv[3] if len(sys.argv) > 3 else "/usr/share/doc/libcgal-dev/data.tar.gz"
    if shutil.which("f3d") is None:
        print("skipped: no f3d to draw pictures")
        return 0
    if not os.environ.get("DISPLAY") and shutil.which("xvfb-run") is None:
        print("skipped: no display and no xvfb-run")
        return 0
    os.makedirs(work, exist_ok=True)
    check_body(symaxis, work)
    if not os.path.exists(tarball):
        if failures:
            return 1
        print("skipped: the camel -> cow part: no CGAL data at " + tarball)
        return 0
    check_camel_cow(symaxis, work, tarball)
    if failures:
        print("%d failure(s)" % len(failures))
        return 1
    print("pictures: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
