#!/usr/bin/env python3
"""Writes samples/scene_labels/assets/town.gltf: a small town square for the scene_labels
sample and the engine's scene tests. Reproducible (no randomness, no pip packages):

    python3 scripts/make_town_gltf.py [output.gltf]

glTF 2.0, one file with the buffer embedded as base64. Units: metres, +Y up, right-handed
(glTF 2.0 §3.4). Every mesh has one primitive with flat normals and its own material
(baseColorFactor, linear). Node tree:

    Town
    ├── Ground, Plaza, Fountain
    ├── Town Hall ── Town Hall Roof
    ├── Clock Tower ── Clock Tower Spire, Clock Face
    ├── Library
    ├── Bakery ── Bakery Roof
    ├── Inn ── Inn Roof
    ├── Market
    └── Smithy
"""
import base64
import json
import math
import os
import struct
import sys


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def normalize(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


class Shape:
    """Flat-shaded convex polyhedron: faces given as vertex loops, wound outwards here."""

    def __init__(self):
        self.positions, self.normals, self.indices = [], [], []

    def face(self, loop, centre):
        n = normalize(cross(sub(loop[1], loop[0]), sub(loop[2], loop[0])))
        if dot(n, sub(loop[0], centre)) < 0:  # make it counter-clockwise seen from outside
            loop = loop[::-1]
            n = [-x for x in n]
        base = len(self.positions)
        self.positions += loop
        self.normals += [n] * len(loop)
        for k in range(1, len(loop) - 1):  # fan
            self.indices += [base, base + k, base + k + 1]


def box(w, h, d, y0=0.0, bottom=False):
    """Box of w (x) by h (y) by d (z) metres standing on y = y0, centred on x and z."""
    s, x, z = Shape(), w / 2, d / 2
    c = [0, y0 + h / 2, 0]
    y1 = y0 + h
    s.face([[-x, y0, z], [x, y0, z], [x, y1, z], [-x, y1, z]], c)      # +z
    s.face([[x, y0, -z], [-x, y0, -z], [-x, y1, -z], [x, y1, -z]], c)  # -z
    s.face([[x, y0, z], [x, y0, -z], [x, y1, -z], [x, y1, z]], c)      # +x
    s.face([[-x, y0, -z], [-x, y0, z], [-x, y1, z], [-x, y1, -z]], c)  # -x
    s.face([[-x, y1, z], [x, y1, z], [x, y1, -z], [-x, y1, -z]], c)    # top
    if bottom:
        s.face([[-x, y0, -z], [x, y0, -z], [x, y0, z], [-x, y0, z]], c)
    return s


def gable(w, h, d):
    """Gable roof on y = 0: ridge along z at height h, eaves at x = +-w/2."""
    s, x, z = Shape(), w / 2, d / 2
    c = [0, h / 3, 0]
    s.face([[-x, 0, z], [x, 0, z], [0, h, z]], c)
    s.face([[x, 0, -z], [-x, 0, -z], [0, h, -z]], c)
    s.face([[x, 0, z], [x, 0, -z], [0, h, -z], [0, h, z]], c)
    s.face([[-x, 0, -z], [-x, 0, z], [0, h, z], [0, h, -z]], c)
    return s


def pyramid(w, h):
    s, x = Shape(), w / 2
    c, apex = [0, h / 4, 0], [0, h, 0]
    corners = [[-x, 0, x], [x, 0, x], [x, 0, -x], [-x, 0, -x]]
    for i in range(4):
        s.face([corners[i], corners[(i + 1) % 4], apex], c)
    return s


def plane(w, d):
    s, x, z = Shape(), w / 2, d / 2
    s.face([[-x, 0, z], [x, 0, z], [x, 0, -z], [-x, 0, -z]], [0, -1, 0])
    return s


def yaw(degrees):
    """Quaternion (x, y, z, w) for a turn about +Y."""
    a = math.radians(degrees) / 2
    return [0.0, math.sin(a), 0.0, math.cos(a)]


# name, shape, linear RGB, translation, yaw (degrees), children (same layout)
TOWN = [
    ("Ground", plane(90, 90), (0.20, 0.36, 0.12), (0, 0, 0), 0, []),
    ("Plaza", box(22, 0.05, 22), (0.52, 0.49, 0.44), (0, 0, 0), 0, []),
    ("Fountain", box(3, 1.0, 3), (0.25, 0.60, 0.80), (0, 0.05, 0), 45, []),
    ("Town Hall", box(12, 7, 7), (0.78, 0.70, 0.55), (0, 0, -15), 0, [
        ("Town Hall Roof", gable(7.6, 3, 12.6), (0.45, 0.10, 0.08), (0, 7, 0), 90, []),
    ]),
    ("Clock Tower", box(3.2, 16, 3.2), (0.62, 0.60, 0.56), (10, 0, -13), 0, [
        ("Clock Tower Spire", pyramid(3.8, 5), (0.12, 0.22, 0.30), (0, 16, 0), 0, []),
        ("Clock Face", box(1.8, 1.8, 0.1), (0.95, 0.95, 0.90), (0, 12.5, 1.65), 0, []),
    ]),
    ("Library", box(8, 6, 11), (0.16, 0.28, 0.70), (-15, 0, -2), 90, []),
    ("Bakery", box(6, 4, 6), (0.85, 0.42, 0.12), (15, 0, 3), -90, [
        ("Bakery Roof", gable(6.6, 2.5, 6.6), (0.35, 0.18, 0.08), (0, 4, 0), 0, []),
    ]),
    ("Inn", box(9, 5, 7), (0.20, 0.52, 0.22), (-10, 0, 13), 135, [
        ("Inn Roof", gable(7.6, 3, 9.6), (0.30, 0.12, 0.10), (0, 5, 0), 90, []),
    ]),
    ("Market", box(6, 2.5, 4), (0.92, 0.80, 0.18), (9, 0, 12), -135, []),
    ("Smithy", box(5, 3.5, 5), (0.26, 0.26, 0.29), (20, 0, -7), -60, []),
]


def build(path):
    blob = bytearray()
    gltf = {
        "asset": {"version": "2.0", "generator": "meshtext scripts/make_town_gltf.py"},
        "scene": 0, "scenes": [{"name": "Town Square", "nodes": [0]}],
        "nodes": [{"name": "Town", "children": []}],
        "meshes": [], "materials": [], "accessors": [], "bufferViews": [],
    }

    def view(data, target):
        while len(blob) % 4:
            blob.append(0)
        gltf["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
        blob.extend(data)
        return len(gltf["bufferViews"]) - 1

    def accessor(bv, component, count, kind, lo=None, hi=None):
        a = {"bufferView": bv, "componentType": component, "count": count, "type": kind}
        if lo is not None:
            a["min"], a["max"] = lo, hi
        gltf["accessors"].append(a)
        return len(gltf["accessors"]) - 1

    def mesh(name, shape, rgb):
        pos = b"".join(struct.pack("<3f", *p) for p in shape.positions)
        nrm = b"".join(struct.pack("<3f", *n) for n in shape.normals)
        idx = struct.pack("<%dH" % len(shape.indices), *shape.indices)
        lo = [min(p[i] for p in shape.positions) for i in range(3)]
        hi = [max(p[i] for p in shape.positions) for i in range(3)]
        n = len(shape.positions)
        p_acc = accessor(view(pos, 34962), 5126, n, "VEC3", lo, hi)
        n_acc = accessor(view(nrm, 34962), 5126, n, "VEC3")
        i_acc = accessor(view(idx, 34963), 5123, len(shape.indices), "SCALAR")
        gltf["materials"].append({"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": [rgb[0], rgb[1], rgb[2], 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.9}})
        gltf["meshes"].append({"name": name, "primitives": [{
            "attributes": {"POSITION": p_acc, "NORMAL": n_acc}, "indices": i_acc,
            "material": len(gltf["materials"]) - 1, "mode": 4}]})
        return len(gltf["meshes"]) - 1

    def node(parent, entry):
        name, shape, rgb, t, turn, children = entry
        n = {"name": name, "mesh": mesh(name, shape, rgb), "translation": [float(v) for v in t]}
        if turn:
            n["rotation"] = yaw(turn)
        gltf["nodes"].append(n)
        index = len(gltf["nodes"]) - 1
        gltf["nodes"][parent]["children"].append(index)
        for child in children:
            n.setdefault("children", [])
            node(index, child)

    for entry in TOWN:
        node(0, entry)
    gltf["buffers"] = [{"byteLength": len(blob),
                        "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}]
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        json.dump(gltf, f, indent=1)
        f.write("\n")
    print("%s: %d nodes, %d meshes, %d bytes of buffer" % (path, len(gltf["nodes"]), len(gltf["meshes"]), len(blob)))


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    build(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "samples", "scene_labels", "assets", "town.gltf"))
