#!/usr/bin/env python3
"""Write the wall meshes of in.rake as ASCII STL (SI units, metres).

    make_meshes.py floor OUT.stl XLO XHI YLO YHI Z [CELL]
        a flat platform: the rectangle XLO..XHI x YLO..YHI at height Z,
        normal +z, split into squares of about CELL (default 50e-6 m),
        two triangles each.

    make_meshes.py blade OUT.stl XFRONT THICK YLO YHI ZBOTTOM HEIGHT [CELL]
        the blade: a bar of rectangular cross-section (x: XFRONT-THICK ..
        XFRONT, z: ZBOTTOM .. ZBOTTOM+HEIGHT) spanning y from YLO to YHI,
        made of its front (x = XFRONT, the face that pushes the powder along
        +x), bottom (z = ZBOTTOM, the edge that sets the gap), back and top
        faces, normals outward. It has NO end caps at y = YLO and y = YHI:
        y is periodic in the DEM, and caps on the periodic boundaries would
        make LIGGGHTS see duplicate elements (design.md); the bar is
        continued by its periodic image instead.

    make_meshes.py wall OUT.stl X YLO YHI ZLO ZHI [CELL]
        a vertical wall: the rectangle YLO..YHI x ZLO..ZHI in the plane
        x = X, normal -x, without end caps (y periodic, as the blade);
        in.rake's gate in front of the supply while it is poured, and the
        step from the supply floor down to the run-in floor.

    make_meshes.py check-floor FLOOR.stl VERDICT.in XLO XHI YLO YHI ZMIN ZMAX
        checks that FLOOR.stl (ASCII or binary STL) is a surface over the
        platform XLO..XHI x YLO..YHI strictly between ZMIN and ZMAX: it
        exists, has triangles, none degenerate or with a coordinate that is
        not a finite number, its extent covers the platform, and its
        triangles seen from above cover at least the platform's area (a
        height field with a hole covers less). Tolerance 0.1 um (1e-7 m),
        far below the smallest particle (8 um radius), in extent, and 1e-6
        relative in area. Writes the verdict as LIGGGHTS commands to
        VERDICT.in, for the deck to `include`: a print of the floor's
        figures, or an ERROR print naming the file and "quit 1".

in.rake calls it through LIGGGHTS' "shell" command with the deck's own
dimensions, so the meshes always match the box (and a shell command's exit
status does not reach LIGGGHTS: hence the verdict file). Python 3 standard
library only.
"""
import math
import os
import struct
import sys


def quad(v0, v1, v2, v3, nu, nv):
    """Triangles of the planar quad v0 v1 v2 v3 (counter-clockwise seen from
    the side the normal points to), split into nu x nv cells."""
    def point(s, t):
        return tuple(
            (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d
            for a, b, c, d in zip(v0, v1, v2, v3))
    tris = []
    for i in range(nu):
        for j in range(nv):
            p00 = point(i / nu, j / nv)
            p10 = point((i + 1) / nu, j / nv)
            p11 = point((i + 1) / nu, (j + 1) / nv)
            p01 = point(i / nu, (j + 1) / nv)
            tris.append((p00, p10, p11))
            tris.append((p00, p11, p01))
    return tris


def ncell(length, cell):
    return max(1, int(math.ceil(length / cell - 1e-9)))


def cross(t):
    """(b - a) x (c - a) of the triangle t = (a, b, c): twice its area
    times its unit normal."""
    a, b, c = t
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def normal(t):
    n = cross(t)
    s = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / s for x in n]


def write_stl(path, name, tris):
    with open(path, "w") as f:
        f.write("solid %s\n" % name)
        for t in tris:
            f.write(" facet normal %.6e %.6e %.6e\n  outer loop\n" % tuple(normal(t)))
            for v in t:
                f.write("   vertex %.12e %.12e %.12e\n" % v)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid %s\n" % name)


def rectangle(out, name, corners, sides, cell):
    """A planar rectangle (corners counter-clockwise seen from its normal,
    sides the lengths of its first two edges) in cells of about `cell`."""
    tris = quad(*corners, ncell(sides[0], cell), ncell(sides[1], cell))
    write_stl(out, name, tris)
    return tris


def floor(out, xlo, xhi, ylo, yhi, z, cell=50e-6):
    if not (xhi > xlo and yhi > ylo):
        sys.exit("make_meshes.py floor: need XHI > XLO and YHI > YLO")
    return rectangle(out, "floor", ((xlo, ylo, z), (xhi, ylo, z), (xhi, yhi, z), (xlo, yhi, z)),
                     (xhi - xlo, yhi - ylo), cell)


def blade(out, xf, thick, ylo, yhi, zb, height, cell=50e-6):
    if not (thick > 0 and height > 0 and yhi > ylo):
        sys.exit("make_meshes.py blade: need THICK > 0, HEIGHT > 0, YHI > YLO")
    xb, zt = xf - thick, zb + height
    ny = ncell(yhi - ylo, cell)
    nz = ncell(height, cell)
    nx = ncell(thick, cell)
    tris = []
    # front x = xf, normal +x: (y, z) counter-clockwise seen from +x
    tris += quad((xf, ylo, zb), (xf, yhi, zb), (xf, yhi, zt), (xf, ylo, zt), ny, nz)
    # back x = xb, normal -x
    tris += quad((xb, ylo, zb), (xb, ylo, zt), (xb, yhi, zt), (xb, yhi, zb), nz, ny)
    # bottom z = zb, normal -z
    tris += quad((xb, ylo, zb), (xb, yhi, zb), (xf, yhi, zb), (xf, ylo, zb), ny, nx)
    # top z = zt, normal +z
    tris += quad((xb, ylo, zt), (xf, ylo, zt), (xf, yhi, zt), (xb, yhi, zt), nx, ny)
    write_stl(out, "blade", tris)
    return tris


def wall(out, x, ylo, yhi, zlo, zhi, cell=50e-6):
    if not (yhi > ylo and zhi > zlo):
        sys.exit("make_meshes.py wall: need YHI > YLO and ZHI > ZLO")
    return rectangle(out, "wall", ((x, ylo, zlo), (x, ylo, zhi), (x, yhi, zhi), (x, yhi, zlo)),
                     (zhi - zlo, yhi - ylo), cell)


class NotASurface(Exception):
    pass


def read_stl(path):
    """Triangles of an ASCII or binary STL file (tuples of 3 vertices)."""
    if not os.path.isfile(path):
        raise NotASurface("the file does not exist")
    data = open(path, "rb").read()
    if not data:
        raise NotASurface("the file is empty")
    if len(data) >= 84:
        count, = struct.unpack("<I", data[80:84])
        if len(data) == 84 + 50 * count:
            tris = []
            for k in range(count):
                v = struct.unpack("<12f", data[84 + 50 * k:84 + 50 * k + 48])
                tris.append((v[3:6], v[6:9], v[9:12]))
            return tris
    try:
        words = data.decode("ascii").split()
    except UnicodeDecodeError:
        raise NotASurface("it is not an STL file (not ASCII, and its size does not match a binary STL)")
    if not words or words[0] != "solid":
        raise NotASurface("it is not an STL file (an ASCII STL starts with 'solid', and its size does not match a binary STL)")
    vertices = []
    for k, w in enumerate(words):
        if w == "vertex":
            try:
                vertex = tuple(float(x) for x in words[k + 1:k + 4])
            except ValueError:
                vertex = ()
            if len(vertex) != 3:
                raise NotASurface("vertex %d is not three numbers" % (len(vertices) + 1))
            vertices.append(vertex)
    if len(vertices) % 3:
        raise NotASurface("it has %d vertices, not a multiple of 3" % len(vertices))
    return [tuple(vertices[k:k + 3]) for k in range(0, len(vertices), 3)]


def check_floor(path, xlo, xhi, ylo, yhi, zmin, zmax):
    """Why FLOOR is not a floor for the platform, or its figures."""
    tol = 1e-7
    tris = read_stl(path)
    if not tris:
        raise NotASurface("it has no triangles")
    coords = [c for t in tris for v in t for c in v]
    if not all(math.isfinite(c) for c in coords):
        raise NotASurface("a vertex coordinate is not a finite number")
    lo = [min(coords[k::3]) for k in range(3)]
    hi = [max(coords[k::3]) for k in range(3)]
    projected = 0.0
    for n, t in enumerate(tris):
        twice_area = cross(t)
        if not any(twice_area):
            raise NotASurface("triangle %d is degenerate (zero area)" % (n + 1))
        projected += 0.5 * abs(twice_area[2])
    extent = "x %.6g..%.6g, y %.6g..%.6g, z %.6g..%.6g m" % (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
    if lo[0] > xlo + tol or hi[0] < xhi - tol or lo[1] > ylo + tol or hi[1] < yhi - tol:
        raise NotASurface("it spans %s and does not cover the platform x %.6g..%.6g, y %.6g..%.6g m"
                          % (extent, xlo, xhi, ylo, yhi))
    if not (lo[2] > zmin and hi[2] < zmax):
        raise NotASurface("it spans %s, not strictly between the box bottom %.6g m and the blade bottom %.6g m"
                          % (extent, zmin, zmax))
    area = (xhi - xlo) * (yhi - ylo)
    if projected < area * (1 - 1e-6):
        raise NotASurface("seen from above its triangles cover %.6g m^2, less than the platform's %.6g m^2: "
                          "it has holes" % (projected, area))
    return "%d triangles, %s" % (len(tris), extent)


def write_floor_verdict(argv):
    if len(argv) != 10:
        sys.exit(__doc__)
    path, verdict = argv[2], argv[3]
    try:
        figures = check_floor(path, *[float(a) for a in argv[4:]])
        text = 'print "in.rake: platform floor %s: %s"\n' % (path, figures)
    except NotASurface as problem:
        text = 'print "ERROR: in.rake: the platform floor %s is not a surface over the platform: %s"\nquit 1\n' % (path, problem)
    with open(verdict, "w") as f:
        f.write(text)


def main(argv):
    if len(argv) < 2 or argv[1] not in ("floor", "blade", "wall", "check-floor"):
        sys.exit(__doc__)
    if argv[1] == "check-floor":
        write_floor_verdict(argv)
        return
    kind, out, nums = argv[1], argv[2], [float(a) for a in argv[3:]]
    if kind == "floor":
        if len(nums) not in (5, 6):
            sys.exit(__doc__)
        tris = floor(out, *nums)
    elif kind == "wall":
        if len(nums) not in (5, 6):
            sys.exit(__doc__)
        tris = wall(out, *nums)
    else:
        if len(nums) not in (6, 7):
            sys.exit(__doc__)
        tris = blade(out, *nums)
    print("make_meshes.py: wrote %s (%d triangles)" % (out, len(tris)))


if __name__ == "__main__":
    main(sys.argv)
