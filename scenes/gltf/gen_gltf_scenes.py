#!/usr/bin/env python3
"""Writes the glTF 2.0 scenes (no downloads; one .gltf file each, its buffer inline as base64).

  python3 gen_gltf_scenes.py [--out D]  writes clearcoat.gltf next to itself (or into D): five
                                        spheres on a floor, one material each (docs/scene.md):
                                        clearcoat, rough dielectric, metal, specular 0
                                        (KHR_materials_specular), unlit; a camera, a point and a
                                        directional light (KHR_lights_punctual); the test
                                        scene_showcase_generated regenerates it and compares
  python3 gen_gltf_scenes.py --dense D  writes D/dense.gltf: a bumpy sphere of about 100,000
                                        triangles under an emissive panel, with a camera, for the
                                        speed figure (not bundled)
"""
import base64
import json
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def uv_sphere(cx, cy, cz, r, nu, nv, bump=0.0):
    """Positions, normals and triangle indices of a UV sphere (poles as fans)."""
    pos, nrm, idx = [], [], []
    for j in range(nv + 1):
        th = math.pi * j / nv
        for i in range(nu):
            ph = 2 * math.pi * i / nu
            n = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
            rr = r * (1 + bump * math.sin(9 * ph) * math.sin(7 * th))
            pos.append((cx + rr * n[0], cy + rr * n[1], cz + rr * n[2]))
            nrm.append(n)
    at = lambda i, j: j * nu + (i % nu)
    for j in range(nv):
        for i in range(nu):
            a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
            if j != 0:
                idx.append((a, c, b))
            if j != nv - 1:
                idx.append((a, d, c))
    return pos, nrm, idx


def quad(corners, normal):
    return list(corners), [normal] * 4, [(0, 1, 2), (0, 2, 3)]


class Gltf:
    """Collects meshes into one buffer and writes a glTF 2.0 document."""

    def __init__(self):
        self.blob = bytearray()
        self.doc = {"asset": {"version": "2.0", "generator": "brdfsim gen_gltf_scenes.py"},
                    "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [],
                    "materials": [], "accessors": [], "bufferViews": []}

    def _view(self, data, target):
        while len(self.blob) % 4:
            self.blob += b"\0"
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": len(self.blob),
                                        "byteLength": len(data), "target": target})
        self.blob += data
        return len(self.doc["bufferViews"]) - 1

    def _accessor(self, view, ctype, count, kind, lo=None, hi=None):
        a = {"bufferView": view, "componentType": ctype, "count": count, "type": kind}
        if lo is not None:
            a["min"], a["max"] = lo, hi
        self.doc["accessors"].append(a)
        return len(self.doc["accessors"]) - 1

    def material(self, m):
        self.doc["materials"].append(m)
        return len(self.doc["materials"]) - 1

    def node(self, n):
        self.doc["nodes"].append(n)
        self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)

    def mesh(self, name, geometry, material):
        pos, nrm, idx = geometry
        pv = self._view(b"".join(struct.pack("<3f", *p) for p in pos), 34962)
        nv = self._view(b"".join(struct.pack("<3f", *n) for n in nrm), 34962)
        iv = self._view(b"".join(struct.pack("<3I", *t) for t in idx), 34963)
        lo = [min(p[k] for p in pos) for k in range(3)]
        hi = [max(p[k] for p in pos) for k in range(3)]
        prim = {"attributes": {"POSITION": self._accessor(pv, 5126, len(pos), "VEC3", lo, hi),
                               "NORMAL": self._accessor(nv, 5126, len(nrm), "VEC3")},
                "indices": self._accessor(iv, 5125, 3 * len(idx), "SCALAR"),
                "material": material}
        self.doc["meshes"].append({"name": name, "primitives": [prim]})
        self.node({"name": name, "mesh": len(self.doc["meshes"]) - 1})

    def write(self, path):
        # Rounded so that the text does not depend on the platform's last float digit.
        self.doc["buffers"] = [{"byteLength": len(self.blob),
                                "uri": "data:application/octet-stream;base64," +
                                       base64.b64encode(bytes(self.blob)).decode()}]
        os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
        with open(path, "w") as f:
            json.dump(self.doc, f, indent=1, sort_keys=True)
            f.write("\n")


def look_at_node(name, eye, target, yfov_deg):
    """A camera node at eye looking at target (glTF cameras look along their -z)."""
    f = [target[k] - eye[k] for k in range(3)]
    yaw = math.atan2(-f[0], -f[2])
    pitch = math.atan2(f[1], math.hypot(f[0], f[2]))
    qy = (0, math.sin(yaw / 2), 0, math.cos(yaw / 2))
    qx = (math.sin(pitch / 2), 0, 0, math.cos(pitch / 2))
    q = (qy[3] * qx[0], qy[1] * qx[3], -qy[1] * qx[0], qy[3] * qx[3])  # qy * qx
    return {"name": name, "camera": 0, "translation": list(eye),
            "rotation": [round(c, 6) for c in q]}, {
        "type": "perspective", "perspective": {"yfov": math.radians(yfov_deg), "znear": 0.05,
                                               "aspectRatio": 16 / 9}}


def clearcoat(d=HERE):
    g = Gltf()
    g.doc["extensionsUsed"] = ["KHR_materials_clearcoat", "KHR_materials_specular",
                               "KHR_materials_unlit", "KHR_lights_punctual"]
    pbr = lambda base, metal, rough: {"baseColorFactor": list(base) + [1.0],
                                      "metallicFactor": metal, "roughnessFactor": rough}
    mats = [
        ("clearcoat_red", pbr((0.6, 0.05, 0.04), 0.0, 0.6),
         {"KHR_materials_clearcoat": {"clearcoatFactor": 1.0, "clearcoatRoughnessFactor": 0.25}}),
        ("rough_dielectric", pbr((0.1, 0.35, 0.12), 0.0, 0.5), None),
        ("gold_metal", pbr((1.0, 0.77, 0.34), 1.0, 0.35), None),
        ("specular_zero", pbr((0.2, 0.3, 0.6), 0.0, 0.3),
         {"KHR_materials_specular": {"specularFactor": 0.0}}),
        ("unlit_white", pbr((0.85, 0.85, 0.8), 0.0, 1.0), {"KHR_materials_unlit": {}}),
    ]
    floor = g.material({"name": "floor", "pbrMetallicRoughness": pbr((0.4, 0.4, 0.38), 0, 0.7)})
    g.mesh("floor", quad([(-6, 0, 3), (6, 0, 3), (6, 0, -3), (-6, 0, -3)], (0, 1, 0)), floor)
    for k, (name, p, ext) in enumerate(mats):
        m = {"name": name, "pbrMetallicRoughness": p}
        if ext:
            m["extensions"] = ext
        g.mesh(name, uv_sphere(-4.4 + 2.2 * k, 1.0, 0, 0.95, 48, 24), g.material(m))
    cam_node, cam = look_at_node("camera", (0, 3.4, 12), (0, 0.9, 0), 36)
    g.doc["cameras"] = [cam]
    g.node(cam_node)
    g.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1, 1, 1], "intensity": 1.4},
        {"type": "directional", "color": [1, 0.9, 0.75], "intensity": 0.35}]}}
    g.node({"name": "key_light", "translation": [-4, 6, 6],
            "extensions": {"KHR_lights_punctual": {"light": 0}}})
    # A directional light shines along its node's -z: turned to travel down and back.
    a = math.radians(-50) / 2
    g.node({"name": "fill_light", "rotation": [round(math.sin(a), 6), 0, 0, round(math.cos(a), 6)],
            "extensions": {"KHR_lights_punctual": {"light": 1}}})
    g.write(os.path.join(d, "clearcoat.gltf"))


def dense(d):
    """A bumpy sphere of 316 x 160 quads less the poles' halves (100,804 triangles)."""
    g = Gltf()
    bumpy = g.material({"name": "bumpy", "pbrMetallicRoughness": {
        "baseColorFactor": [0.5, 0.3, 0.2, 1], "metallicFactor": 0, "roughnessFactor": 0.4}})
    g.mesh("bumpy", uv_sphere(0, 0, 0, 1, 316, 160, bump=0.04), bumpy)
    panel = g.material({"name": "panel", "emissiveFactor": [1, 1, 1],
                        "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1]}})
    g.mesh("panel", quad([(-0.6, 2.5, 1.2), (0.6, 2.5, 1.2), (0.6, 2.5, 0), (-0.6, 2.5, 0)],
                         (0, -1, 0)), panel)
    cam_node, cam = look_at_node("camera", (0, 0.5, 2.6), (0, 0, 0), 40)
    g.doc["cameras"] = [cam]
    g.node(cam_node)
    g.write(os.path.join(d, "dense.gltf"))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--dense":
        dense(sys.argv[2])
    elif len(sys.argv) == 3 and sys.argv[1] == "--out":
        clearcoat(sys.argv[2])
    elif len(sys.argv) == 1:
        clearcoat()
    else:
        sys.exit(__doc__)
