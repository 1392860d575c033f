#!/usr/bin/env python3
"""Maps CGAL's camel onto CGAL's cow with the Python module symaxis, carries a colour field through
the map and draws both meshes side by side with matplotlib (a PNG, no display needed).

    PYTHONPATH=build/python python3 examples/Symmetry_axis_correspondence/python/map_and_plot.py \
        [A.off B.off] [-o camel_to_cow.png]

Without A and B, camel.off and cow.off are taken from CGAL's data (Debian's libcgal-demo:
/usr/share/doc/libcgal-dev/data.tar.gz), extracted once into --data-dir. The camel is coloured by
position (red along x, green along y, blue along z) and each cow vertex gets the colour
interpolated at its place on the camel (symaxis.transfer(), as `symaxis transfer --colors`).
Needs numpy and matplotlib (Debian: python3-numpy, python3-matplotlib).
"""

import argparse
import os
import sys
import tarfile
import tempfile

import numpy as np
import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

import symaxis  # noqa: E402

CGAL_DATA = "/usr/share/doc/libcgal-dev/data.tar.gz"


def cgal_meshes(folder, names=("camel.off", "cow.off")):
    """The paths of CGAL's meshes `names`, extracted from Debian's archive into `folder` if needed."""
    paths = [os.path.join(folder, "data", "meshes", n) for n in names]
    missing = [n for n, p in zip(names, paths) if not os.path.exists(p)]
    if missing:
        if not os.path.exists(CGAL_DATA):
            sys.exit("map_and_plot.py: %s not found (Debian: apt-get install libcgal-demo); give A and B" % CGAL_DATA)
        with tarfile.open(CGAL_DATA) as archive:
            for n in missing:
                archive.extract("data/meshes/" + n, folder)
    return paths


def draw(ax, V, F, colours, title):
    """The mesh seen from its side, y up, its longer horizontal axis to the right: its triangles
    projected, back to front, each in the mean colour of its corners, shaded by its normal."""
    h = 0 if np.ptp(V[:, 0]) >= np.ptp(V[:, 2]) else 2
    right, up = np.eye(3)[h], np.eye(3)[1]
    forward = np.cross(up, right)  # the direction the camera looks in
    tri = V[F]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1), 1e-300)[:, None]
    light = -forward + 0.5 * up - 0.3 * right
    shade = 0.35 + 0.65 * np.abs(normals @ (light / np.linalg.norm(light)))
    face_colours = np.clip(colours[F].mean(axis=1) * shade[:, None], 0, 1)
    order = np.argsort(-(tri @ forward).mean(axis=1))  # the farthest first
    ax.add_collection(PolyCollection(tri[order][:, :, [h, 1]], facecolors=face_colours[order],
                                     edgecolors=face_colours[order], linewidths=0.3))  # edges: no seams
    ax.set_xlim(V[:, h].min(), V[:, h].max())
    ax.set_ylim(V[:, 1].min(), V[:, 1].max())
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title(title)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("meshes", nargs="*", metavar="MESH", help="the source and target meshes (default: CGAL's camel and cow)")
    parser.add_argument("-o", "--out", default="camel_to_cow.png", help="the PNG written (default: %(default)s)")
    parser.add_argument("--data-dir", default=os.path.join(tempfile.gettempdir(), "symaxis_cgal_data"),
                        help="where CGAL's meshes are extracted (default: %(default)s)")
    parser.add_argument("--threads", type=int, default=None, help="at most this many threads (default: every core)")
    args = parser.parse_args(argv)
    if len(args.meshes) not in (0, 2):
        parser.error("give two meshes, or none for CGAL's camel and cow")
    a, b = args.meshes if args.meshes else cgal_meshes(args.data_dir)

    A = symaxis.read_mesh(a)                                   # (V, F), indexed as the file
    B = symaxis.read_mesh(b)
    c = symaxis.find_surface_correspondence(A, B, threads=args.threads)
    colours = (A[0] - A[0].min(axis=0)) / np.ptp(A[0], axis=0)  # the source coloured by position
    carried = symaxis.transfer(c, colours)                     # one colour per target vertex

    print("%s -> %s: %s map kept, confidence %.3f; %d vertices mapped onto %d"
          % (os.path.basename(a), os.path.basename(b), c.method, c.confidence, len(c.p2p), len(B[0])))
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), facecolor="white")
    draw(axes[0], A[0], A[1], colours, os.path.basename(a) + " (coloured by position)")
    draw(axes[1], B[0], B[1], carried, os.path.basename(b) + " (colours carried by the map)")
    fig.suptitle("symaxis.find_surface_correspondence(): %s map, confidence %.2f" % (c.method, c.confidence))
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print("wrote " + args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
