#!/usr/bin/env python3
"""Renders labelled PLY meshes written by `design-study geometry` to one PNG (patches coloured).

Needs Debian's python3-matplotlib:   /usr/bin/python3 scripts/render_plowshares.py out.png a.ply b.ply ...
"""
import struct
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

COLOURS = {"left_face": "#1f77b4", "right_face": "#2ca02c", "nose": "#9467bd",
           "rear_surface": "#ff7f0e", "lobe_left": "#d62728", "lobe_right": "#e377c2",
           "back": "#bbbbbb", "edge": "#888888", "bottom": "#8c564b", "rod": "#555555"}


def read_ply(path):
    with open(path, "rb") as f:
        names, nv, nf, binary = {}, 0, 0, False
        while True:
            line = f.readline().decode().strip()
            if line.startswith("format"):
                binary = "binary" in line
            elif line.startswith("comment plowshare patch"):
                _, _, _, i, name = line.split()
                names[int(i)] = name
            elif line.startswith("element vertex"):
                nv = int(line.split()[2])
            elif line.startswith("element face"):
                nf = int(line.split()[2])
            elif line == "end_header":
                break
        if binary:
            verts = [struct.unpack("<3d", f.read(24)) for _ in range(nv)]
            faces = []
            for _ in range(nf):
                _, a, b, c, p = struct.unpack("<B3IH", f.read(15))
                faces.append((a, b, c, p))
        else:
            rest = f.read().decode().split()
            verts = [tuple(map(float, rest[3 * i:3 * i + 3])) for i in range(nv)]
            o = 3 * nv
            faces = [tuple(map(int, rest[o + 5 * i + 1:o + 5 * i + 5])) for i in range(nf)]
    return verts, faces, names


def main():
    out, paths = sys.argv[1], sys.argv[2:]
    fig = plt.figure(figsize=(5 * len(paths), 5))
    for k, path in enumerate(paths):
        verts, faces, names = read_ply(path)
        ax = fig.add_subplot(1, len(paths), k + 1, projection="3d")
        # Shown at the most loaded position: turned 90 deg about the shaft (y), rod pointing
        # down, moving towards -x; viewed from ahead and slightly above.
        verts = [(z, y, -x) for x, y, z in verts]
        polys = [[verts[a], verts[b], verts[c]] for a, b, c, _ in faces]
        colours = [COLOURS.get(names.get(p, ""), "#cccccc") for *_, p in faces]
        ax.add_collection3d(Poly3DCollection(polys, facecolors=colours, edgecolors="none", linewidths=0))
        ax.set_xlim(-0.13, 0.13)
        ax.set_ylim(-0.15, 0.15)
        ax.set_zlim(-0.26, 0.0)
        ax.set_box_aspect((0.26, 0.30, 0.26))
        ax.view_init(elev=25, azim=215)
        ax.set_title(path.split("/")[-1].replace(".ply", ""))
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y (axis) [m]")
        ax.set_zlabel("z [m]")
    fig.tight_layout()
    fig.savefig(out, dpi=90)


if __name__ == "__main__":
    main()
