#!/usr/bin/env python3
"""Writes the OBJ/MTL scenes (no downloads).

  python3 gen_obj_scenes.py [--out D]  writes showcase.obj + showcase.mtl next to itself (or into
                                       D): seven spheres on a floor, one material each
                                       (docs/scene.md), and cornell.obj + cornell.mtl: a
                                       Cornell box lit by its own Ke lamp; the test
                                       scene_showcase_generated regenerates them into a
                                       scratch folder and compares
  python3 gen_obj_scenes.py --dense D  writes D/dense.obj + D/dense.mtl: one bumpy sphere of
                                       160,000 triangles for the speed figure (not bundled)
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# name, Kd, Ks, Ns, illum (None: no illum line), centre x, smooth
SHOWCASE = [
    ("ns1_rough", (0.55, 0.12, 0.10), (0.8, 0.8, 0.8), 1, 2, -7.5, True),
    ("ns10", (0.60, 0.35, 0.08), (0.8, 0.8, 0.8), 10, 2, -5.0, True),
    ("ns100_no_illum_line", (0.15, 0.45, 0.15), (0.8, 0.8, 0.8), 100, None, -2.5, True),
    ("ns1000", (0.10, 0.35, 0.50), (0.9, 0.9, 0.9), 1000, 2, 0.0, True),
    ("ns300_5_faceted", (0.40, 0.15, 0.50), (0.8, 0.8, 0.8), 300.5, 2, 2.5, False),
    ("matte_by_illum", (0.55, 0.45, 0.20), (0.8, 0.8, 0.8), 200, 1, 5.0, True),
    ("matte_by_ks", (0.20, 0.30, 0.60), (0.0, 0.0, 0.0), 200, 2, 7.5, True),
]
FLOOR = ("floor", (0.35, 0.35, 0.32), (0.25, 0.25, 0.25), 30, 2)


def sphere(out, cx, cy, cz, r, nu, nv, smooth, base):
    """Appends a UV sphere's v/vn/f lines to out; returns the vertex count written."""
    pts = []
    for j in range(nv + 1):
        th = math.pi * j / nv
        for i in range(nu):
            ph = 2 * math.pi * i / nu
            n = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
            pts.append(n)
            out.append("v %.6f %.6f %.6f" % (cx + r * n[0], cy + r * n[1], cz + r * n[2]))
            if smooth:
                out.append("vn %.6f %.6f %.6f" % n)
    idx = lambda i, j: base + j * nu + (i % nu) + 1
    for j in range(nv):
        for i in range(nu):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            tris = [] if j == 0 else [(a, b, c)]
            if j != nv - 1:
                tris.append((a, c, d))
            if j == 0:
                tris = [(a, c, d)]
            for t in tris:
                if smooth:
                    out.append("f %d//%d %d//%d %d//%d" % (t[0], t[0], t[1], t[1], t[2], t[2]))
                else:
                    out.append("f %d %d %d" % t)
    return len(pts)


def shift_normals(lines, count, normals):
    """A smooth sphere's lines with its vn references moved past the normals written before it.

    sphere() numbers a vertex's normal as the vertex itself (count vertices came before it);
    vertex normals are counted per file, so a face's vn is shifted to follow the `normals` before.
    """
    fixed = []
    for ln in lines:
        if ln.startswith("f "):
            parts = []
            for c in ln.split()[1:]:
                v, vn = c.split("//")
                parts.append("%s//%d" % (v, int(vn) - count + normals))
            ln = "f " + " ".join(parts)
        fixed.append(ln)
    return fixed


def mtl_block(name, kd, ks, ns, illum):
    lines = ["newmtl " + name, "Ka 0.1 0.1 0.1", "Kd %g %g %g" % kd, "Ks %g %g %g" % ks,
             "Ns %g" % ns, "d 1"]
    if illum is not None:
        lines.append("illum %d" % illum)
    return "\n".join(lines) + "\n\n"


def showcase(d=HERE):
    obj = ["# seven spheres on a floor, one MTL material each; written by gen_obj_scenes.py",
           "mtllib showcase.mtl"]
    count = 0
    obj += ["o floor", "usemtl floor"]
    for x, z in ((-9, -2.5), (9, -2.5), (9, 3), (-9, 3)):
        obj.append("v %g -1 %g" % (x, z))
    obj += ["vn 0 1 0", "f 1//1 4//1 3//1 2//1"]
    count = 4
    # Vertex normals are counted per file: the floor's is vn 1, the spheres' follow it.
    normals = 1
    for name, _, _, _, _, cx, smooth in SHOWCASE:
        obj += ["o " + name, "usemtl " + name]
        lines = []
        n = sphere(lines, cx, 0.05, 0, 1.05, 48, 24, smooth, count)
        if smooth:
            lines = shift_normals(lines, count, normals)
            normals += n
        obj += lines
        count += n
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "showcase.obj"), "w") as f:
        f.write("\n".join(obj) + "\n")
    with open(os.path.join(d, "showcase.mtl"), "w") as f:
        f.write("# materials of showcase.obj: Ns 1..1000, one highlight off by illum, one by Ks\n\n")
        f.write(mtl_block(*FLOOR))
        for name, kd, ks, ns, illum, _, _ in SHOWCASE:
            f.write(mtl_block(name, kd, ks, ns, illum))


# The Cornell box: x, z in [-1, 1], y in [0, 2], open towards +z. name, Kd, Ks, Ns, Ke.
CORNELL = {
    "white": ((0.73, 0.73, 0.73), (0, 0, 0), 1, None),
    "red": ((0.63, 0.065, 0.05), (0, 0, 0), 1, None),
    "green": ((0.14, 0.45, 0.091), (0, 0, 0), 1, None),
    "light": ((0.78, 0.78, 0.78), (0, 0, 0), 1, (1.2, 1.1, 0.9)),
    "glossy_sphere": ((0.2, 0.3, 0.6), (0.8, 0.8, 0.8), 5, None),
    "shiny_sphere": ((0.6, 0.5, 0.15), (0.9, 0.9, 0.9), 300, None),
    "tall_box": ((0.6, 0.6, 0.6), (0.5, 0.5, 0.5), 8, None),
}


def quad(obj, count, corners):
    """Appends one quad (4 corners, counter-clockwise seen from its lit side); returns count."""
    for c in corners:
        obj.append("v %g %g %g" % c)
    obj.append("f %d %d %d %d" % (count + 1, count + 2, count + 3, count + 4))
    return count + 4


def cornell(d=HERE):
    obj = ["# a Cornell box lit by its own Ke lamp, open towards +z; written by gen_obj_scenes.py",
           "mtllib cornell.mtl"]
    walls = [("white", [(-1, 0, 1), (1, 0, 1), (1, 0, -1), (-1, 0, -1)]),      # floor
             ("white", [(-1, 2, -1), (1, 2, -1), (1, 2, 1), (-1, 2, 1)]),      # ceiling
             ("white", [(-1, 0, -1), (1, 0, -1), (1, 2, -1), (-1, 2, -1)]),    # back
             ("red", [(-1, 0, 1), (-1, 0, -1), (-1, 2, -1), (-1, 2, 1)]),      # left
             ("green", [(1, 0, -1), (1, 0, 1), (1, 2, 1), (1, 2, -1)]),        # right
             ("light", [(-0.25, 1.99, -0.25), (0.25, 1.99, -0.25), (0.25, 1.99, 0.25),
                        (-0.25, 1.99, 0.25)])]
    count = 0
    for name, corners in walls:
        obj += ["usemtl " + name]
        count = quad(obj, count, corners)
    # The tall box: 0.6 x 1.2 x 0.6, turned by 17 degrees, at the back left.
    a = math.radians(17)
    foot = [(-0.3, -0.3), (0.3, -0.3), (0.3, 0.3), (-0.3, 0.3)]
    foot = [(-0.35 + x * math.cos(a) - z * math.sin(a), -0.35 + x * math.sin(a) + z * math.cos(a))
            for x, z in foot]
    obj += ["o tall_box", "usemtl tall_box"]
    count = quad(obj, count, [(x, 1.2, z) for x, z in reversed(foot)])
    for k in range(4):
        (x0, z0), (x1, z1) = foot[k], foot[(k + 1) % 4]
        count = quad(obj, count, [(x1, 0, z1), (x0, 0, z0), (x0, 1.2, z0), (x1, 1.2, z1)])
    normals = 0
    for name, (cx, cy, cz, r) in (("glossy_sphere", (0.4, 0.35, 0.3, 0.35)),
                                  ("shiny_sphere", (-0.45, 0.25, 0.55, 0.25))):
        obj += ["o " + name, "usemtl " + name]
        lines = []
        n = sphere(lines, cx, cy, cz, r, 48, 24, True, count)
        obj += shift_normals(lines, count, normals)
        normals += n
        count += n
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "cornell.obj"), "w") as f:
        f.write("\n".join(obj) + "\n")
    with open(os.path.join(d, "cornell.mtl"), "w") as f:
        f.write("# materials of cornell.obj: matte walls, a Ke lamp, three glossy objects\n\n")
        for name, (kd, ks, ns, ke) in CORNELL.items():
            block = mtl_block(name, kd, ks, ns, 2 if max(ks) > 0 else 1)
            f.write(block if ke is None else block.replace("\n\n", "\nKe %g %g %g\n\n" % ke))


def dense(d):
    """A bumpy sphere: 400 x 200 quads less the poles' halves, 159,600 triangles."""
    obj = ["# a bumpy sphere for the speed figure; written by gen_obj_scenes.py --dense",
           "mtllib dense.mtl", "usemtl bumpy"]
    nu, nv = 400, 200
    for j in range(nv + 1):
        th = math.pi * j / nv
        for i in range(nu):
            ph = 2 * math.pi * i / nu
            r = 1 + 0.04 * math.sin(9 * ph) * math.sin(7 * th)
            obj.append("v %.6f %.6f %.6f" % (r * math.sin(th) * math.cos(ph), r * math.cos(th),
                                             r * math.sin(th) * math.sin(ph)))
    idx = lambda i, j: j * nu + (i % nu) + 1
    for j in range(nv):
        for i in range(nu):
            a, b, c, e = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            if j != 0:
                obj.append("f %d %d %d" % (a, b, c))
            if j != nv - 1:
                obj.append("f %d %d %d" % (a, c, e))
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "dense.obj"), "w") as f:
        f.write("\n".join(obj) + "\n")
    with open(os.path.join(d, "dense.mtl"), "w") as f:
        f.write(mtl_block("bumpy", (0.5, 0.3, 0.2), (0.8, 0.8, 0.8), 64, 2))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--dense":
        dense(sys.argv[2])
    elif len(sys.argv) == 3 and sys.argv[1] == "--out":
        showcase(sys.argv[2])
        cornell(sys.argv[2])
    elif len(sys.argv) == 1:
        showcase()
        cornell()
    else:
        sys.exit(__doc__)
