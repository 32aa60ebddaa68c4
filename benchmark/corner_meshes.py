#!/usr/bin/env python3
# The meshes of the "quadratic corners" measurement (issue 9): 100k disjoint
# tetrahedra (400k vertices and faces), a one-component sphere of the same
# face count, and a 1M-face sphere.  `benchmark/corner_meshes.py DIR`, then
# `time reeb_skeleton DIR/X.off --quiet [--method mortara]` for each.
import math, os, sys
out = sys.argv[1] if len(sys.argv) > 1 else '.'
os.makedirs(out, exist_ok=True)
def sphere(path, n):
    # UV sphere: n rings x 2n segments, closed by two poles: 4n(n-1) faces
    m = 2*n
    vs = [(0,0,1)]
    for i in range(1, n):
        t = math.pi*i/n
        for j in range(m):
            p = 2*math.pi*j/m
            vs.append((math.sin(t)*math.cos(p), math.sin(t)*math.sin(p), math.cos(t)))
    vs.append((0,0,-1))
    fs = []
    idx = lambda i,j: 1+(i-1)*m+(j%m)
    for j in range(m): fs.append((0, idx(1,j), idx(1,j+1)))
    for i in range(1, n-1):
        for j in range(m):
            a,b,c,d = idx(i,j), idx(i+1,j), idx(i+1,j+1), idx(i,j+1)
            fs.append((a,b,c)); fs.append((a,c,d))
    last = len(vs)-1
    for j in range(m): fs.append((last, idx(n-1,j+1), idx(n-1,j)))
    with open(path,'w') as f:
        f.write("OFF\n%d %d 0\n" % (len(vs), len(fs)))
        f.writelines("%.9g %.9g %.9g\n" % v for v in vs)
        f.writelines("3 %d %d %d\n" % t for t in fs)
def tets(path, k):
    with open(path,'w') as f:
        f.write("OFF\n%d %d 0\n" % (4*k, 4*k))
        for i in range(k):
            x, y = (i % 1000)*3.0, (i // 1000)*3.0
            for v in [(0,0,0),(1,0,0),(0,1,0),(0,0,1)]:
                f.write("%g %g %g\n" % (x+v[0], y+v[1], v[2]))
        for i in range(k):
            b = 4*i
            for t in [(0,2,1),(0,1,3),(0,3,2),(1,2,3)]:
                f.write("3 %d %d %d\n" % (b+t[0], b+t[1], b+t[2]))
tets(out + '/tets100k.off', 100000)
sphere(out + '/sphere400k.off', 317)   # 4*317*316 = 400,688 faces
sphere(out + '/sphere1M.off', 500)     # 4*500*499 = 998,000 faces
