# Copyright (c) 2026 Reeb_skeleton developers.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Colours an OFF mesh by one value per vertex (a `--function FILE` of the
# reeb_skeleton program): blue (low) to red (high), with darker bands at
# BANDS equal steps; writes an ASCII PLY for render_ply.
#
#   python3 colour_vertex_values.py MESH.off VALUES.txt OUT.ply [BANDS]
import sys, math
off, vals, out = sys.argv[1], sys.argv[2], sys.argv[3]
bands = float(sys.argv[4]) if len(sys.argv) > 4 else 12
tok = open(off).read().split()
assert tok[0] == 'OFF'
nv, nf = int(tok[1]), int(tok[2]); i = 4
pts = [tok[i+3*k:i+3*k+3] for k in range(nv)]; i += 3*nv
faces = []
for _ in range(nf):
    n = int(tok[i]); faces.append(tok[i+1:i+1+n]); i += 1+n
v = [float(x) for x in open(vals)]
lo, hi = min(v), max(v)
def cmap(t):
    # blue -> cyan -> yellow -> red
    stops = [(0,(40,60,200)),(0.35,(60,200,220)),(0.65,(240,220,60)),(1,(210,40,30))]
    for (a,ca),(b,cb) in zip(stops, stops[1:]):
        if t <= b:
            u = (t-a)/(b-a); return [int(ca[j]+u*(cb[j]-ca[j])) for j in range(3)]
    return list(stops[-1][1])
with open(out,'w') as f:
    f.write('ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n' % (nv, nf))
    for p, x in zip(pts, v):
        t = (x-lo)/(hi-lo) if hi > lo else 0
        c = cmap(t)
        if (t*bands) % 1 < 0.08: c = [int(0.35*q) for q in c]
        f.write('%s %s %s %d %d %d\n' % (p[0],p[1],p[2],c[0],c[1],c[2]))
    for fc in faces: f.write('%d %s\n' % (len(fc), ' '.join(fc)))
