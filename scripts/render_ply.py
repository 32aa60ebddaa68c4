#!/usr/bin/env python3
# Copyright (c) 2026 Reeb_skeleton developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Renders coloured ASCII PLY meshes (as written by Reeb_skeleton::IO::write_ply)
to one PNG, headless and with the standard library only: a z-buffered
rasteriser with Lambert shading of the face (or vertex) colours, orthographic
view, several meshes side by side.

  scripts/render_ply.py OUT.png MESH.ply [MESH.ply ...]
      [--width 480] [--height 480] [--azimuth 30] [--elevation 15] [--up y|z]

Why not a package: the machines this runs on have no numpy, no Pillow and no
OpenGL; a PNG is a zlib stream with a few chunks.
"""
import argparse
import math
import struct
import sys
import zlib


def read_ply(path):
    with open(path, "r") as f:
        lines = f.read().split("\n")
    if not lines or lines[0].strip() != "ply":
        raise ValueError(path + ": not a PLY file")
    i = 1
    nv = nf = 0
    vprops, fprops = [], []
    current = None
    while lines[i].strip() != "end_header":
        w = lines[i].split()
        if w and w[0] == "format" and w[1] != "ascii":
            raise ValueError(path + ": only ASCII PLY is supported")
        if w and w[0] == "element":
            current = w[1]
            if current == "vertex":
                nv = int(w[2])
            elif current == "face":
                nf = int(w[2])
        elif w and w[0] == "property":
            (vprops if current == "vertex" else fprops).append(w[-1])
        i += 1
    i += 1
    pts, vcol = [], []
    for k in range(nv):
        w = lines[i + k].split()
        d = dict(zip(vprops, w))
        pts.append((float(d["x"]), float(d["y"]), float(d["z"])))
        vcol.append((int(d.get("red", 200)), int(d.get("green", 200)), int(d.get("blue", 200))))
    i += nv
    faces, fcol = [], []
    for k in range(nf):
        w = lines[i + k].split()
        m = int(w[0])
        ids = [int(x) for x in w[1:1 + m]]
        rest = w[1 + m:]
        for j in range(1, m - 1):
            faces.append((ids[0], ids[j], ids[j + 1]))
            fcol.append(tuple(int(x) for x in rest[:3]) if len(rest) >= 3 else None)
    return pts, vcol, faces, fcol


def write_png(path, width, height, rgb):
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        raw.extend(rgb[y * width * 3:(y + 1) * width * 3])

    def chunk(tag, data):
        c = struct.pack(">I", len(data)) + tag + data
        return c + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def view_transform(pts, azimuth, elevation, up):
    # Rotate so that `up` is the screen's y; then about y by azimuth, about x by elevation.
    if up == "z":
        pts = [(x, z, -y) for (x, y, z) in pts]
    a, e = math.radians(azimuth), math.radians(elevation)
    ca, sa, ce, se = math.cos(a), math.sin(a), math.cos(e), math.sin(e)
    out = []
    for (x, y, z) in pts:
        x1, z1 = ca * x + sa * z, -sa * x + ca * z
        y2, z2 = ce * y - se * z1, se * y + ce * z1
        out.append((x1, y2, z2))
    return out


def render(meshes, width, height, azimuth, elevation, up):
    n = len(meshes)
    W = width * n
    rgb = bytearray([255] * (W * height * 3))
    zbuf = [-float("inf")] * (W * height)
    light = (0.3, 0.5, 0.8)
    ln = math.sqrt(sum(c * c for c in light))
    light = tuple(c / ln for c in light)
    for idx, (pts, vcol, faces, fcol) in enumerate(meshes):
        p = view_transform(pts, azimuth, elevation, up)
        xs, ys = [q[0] for q in p], [q[1] for q in p]
        cx, cy = 0.5 * (min(xs) + max(xs)), 0.5 * (min(ys) + max(ys))
        span = max(max(xs) - min(xs), max(ys) - min(ys)) or 1.0
        s = 0.92 * min(width, height) / span
        ox = idx * width
        scr = [(ox + width / 2 + s * (q[0] - cx), height / 2 - s * (q[1] - cy), q[2]) for q in p]
        for fi, (i, j, k) in enumerate(faces):
            a, b, c = scr[i], scr[j], scr[k]
            # Normal in view space (orthographic: from the original rotated points).
            pa, pb, pc = p[i], p[j], p[k]
            ux, uy, uz = pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]
            vx, vy, vz = pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2]
            nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
            nl = math.sqrt(nx * nx + ny * ny + nz * nz) or 1.0
            shade = abs(nx * light[0] + ny * light[1] + nz * light[2]) / nl
            shade = 0.25 + 0.75 * shade
            col = fcol[fi] if fcol[fi] is not None else tuple(
                (vcol[i][t] + vcol[j][t] + vcol[k][t]) // 3 for t in range(3))
            col = tuple(min(255, int(cc * shade)) for cc in col)
            minx, maxx = max(int(min(a[0], b[0], c[0])), ox), min(int(max(a[0], b[0], c[0])) + 1, ox + width - 1)
            miny, maxy = max(int(min(a[1], b[1], c[1])), 0), min(int(max(a[1], b[1], c[1])) + 1, height - 1)
            den = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1])
            if abs(den) < 1e-12:
                continue
            for y in range(miny, maxy + 1):
                py = y + 0.5
                for x in range(minx, maxx + 1):
                    px = x + 0.5
                    w0 = ((b[1] - c[1]) * (px - c[0]) + (c[0] - b[0]) * (py - c[1])) / den
                    w1 = ((c[1] - a[1]) * (px - c[0]) + (a[0] - c[0]) * (py - c[1])) / den
                    w2 = 1.0 - w0 - w1
                    if w0 < 0 or w1 < 0 or w2 < 0:
                        continue
                    z = w0 * a[2] + w1 * b[2] + w2 * c[2]
                    o = y * W + x
                    if z > zbuf[o]:
                        zbuf[o] = z
                        rgb[3 * o:3 * o + 3] = bytes(col)
    return W, rgb


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("meshes", nargs="+")
    ap.add_argument("--width", type=int, default=480)
    ap.add_argument("--height", type=int, default=480)
    ap.add_argument("--azimuth", type=float, default=30.0)
    ap.add_argument("--elevation", type=float, default=15.0)
    ap.add_argument("--up", choices=["y", "z"], default="y")
    args = ap.parse_args()
    meshes = [read_ply(m) for m in args.meshes]
    W, rgb = render(meshes, args.width, args.height, args.azimuth, args.elevation, args.up)
    write_png(args.out, W, args.height, rgb)
    return 0


if __name__ == "__main__":
    sys.exit(main())
