#!/usr/bin/env python3
"""Writes the seed corpora of the file readers' targets: fuzz/corpus/fuzz_mesh/ (byte 0 picks
the format, see fuzz_mesh.cpp; then the file) and fuzz/corpus/fuzz_scene_file/ (scene
documents). Mesh seeds: the committed test meshes (tests/data/mesh), the hostile files
(tests/data/hostile), and small files of every format and encoding built here: ASCII and
binary PLY (little- and big-endian, float and double, lists of several count types), binary and
ASCII STL (binary STL is little-endian by definition), OBJ with uvs, normals and materials, OFF
variants (COFF, NOFF, STOFF). The OM seeds (om-*.om) were written by OpenMesh 9's own writer
and are committed as they are (this script leaves them alone).

Run from anywhere: python3 fuzz/make_reader_corpus.py. Deterministic.
"""
import json
import pathlib
import struct

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
FORMATS = {"obj": 0, "off": 1, "ply": 2, "stl": 3, "om": 4}

TETRA = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def ply_binary(endian, coordinate="float", count_type="uchar", index_type="int"):
    codes = {"float": "f", "double": "d", "uchar": "B", "ushort": "H", "uint": "I", "int": "i",
             "char": "b", "short": "h"}
    header = ("ply\nformat binary_%s_endian 1.0\ncomment seed\nelement vertex 4\n"
              "property %s x\nproperty %s y\nproperty %s z\nproperty uchar red\n"
              "element face 4\nproperty list %s %s vertex_indices\nend_header\n"
              % ("little" if endian == "<" else "big", coordinate, coordinate, coordinate,
                 count_type, index_type))
    body = b""
    for v in TETRA:
        body += struct.pack(endian + 3 * codes[coordinate] + "B", *v, 200)
    for f in FACES:
        body += struct.pack(endian + codes[count_type] + 3 * codes[index_type], 3, *f)
    return header.encode() + body


def ply_ascii():
    return ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
            "element face 4\nproperty list uchar int vertex_indices\nelement edge 0\n"
            "property int vertex1\nend_header\n"
            + "".join("%g %g %g 0 0 1\n" % v for v in TETRA)
            + "".join("3 %d %d %d\n" % f for f in FACES)).encode()


def stl_binary():
    body = b"seed".ljust(80, b"\0") + struct.pack("<I", len(FACES))
    for f in FACES:
        body += struct.pack("<3f", 0, 0, 0)
        for i in f:
            body += struct.pack("<3f", *TETRA[i])
        body += struct.pack("<H", 0)
    return body


def stl_ascii():
    text = "solid seed\n"
    for f in FACES:
        text += "facet normal 0 0 0\nouter loop\n"
        text += "".join("vertex %g %g %g\n" % TETRA[i] for i in f)
        text += "endloop\nendfacet\n"
    return (text + "endsolid seed\n").encode()


def obj_full():
    return ("mtllib missing.mtl\nusemtl red\no tetra\ng group\n"
            + "".join("v %g %g %g\n" % v for v in TETRA)
            + "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
            + "f 1/1/1 3/3/1 2/2/1\nf 1/1 2/2 4/3\nf 1//1 4//1 3//1\nf -3 -2 -1\n").encode()


def off_variant(keyword, extra):
    return (keyword + "\n4 4 6\n" + "".join("%g %g %g %s\n" % (*v, extra) for v in TETRA)
            + "".join("3 %d %d %d\n" % f for f in FACES)).encode()


def mesh_seeds():
    seeds = {}
    for directory in ("mesh", "hostile"):
        for path in sorted((ROOT / "tests" / "data" / directory).iterdir()):
            if path.suffix[1:] in FORMATS:
                seeds["%s-%s" % (directory, path.name)] = (path.suffix[1:], path.read_bytes())
    for endian in "<>":
        name = "le" if endian == "<" else "be"
        seeds["ply-binary-%s-float.ply" % name] = ("ply", ply_binary(endian))
        seeds["ply-binary-%s-double.ply" % name] = ("ply", ply_binary(endian, "double", "ushort", "uint"))
    seeds["ply-ascii-normals.ply"] = ("ply", ply_ascii())
    seeds["stl-binary.stl"] = ("stl", stl_binary())
    seeds["stl-ascii.stl"] = ("stl", stl_ascii())
    seeds["obj-uv-normals-materials.obj"] = ("obj", obj_full())
    # Material libraries that exist: the input itself (fuzz_mesh writes it to input.obj, a
    # regular file, which OpenMesh then reads as one) and its folder (refused).
    triangle = "".join("v %g %g %g\n" % v for v in TETRA[:3]) + "f 1 2 3\n"
    seeds["obj-material-library-self.obj"] = ("obj", ("mtllib input.obj\nusemtl v\n" + triangle).encode())
    seeds["obj-material-library-folder.obj"] = ("obj", ("mtllib .\n" + triangle).encode())
    seeds["off-coff.off"] = ("off", off_variant("COFF", "255 0 0 255"))
    seeds["off-noff.off"] = ("off", off_variant("NOFF", "0 0 1"))
    seeds["off-stoff.off"] = ("off", off_variant("STOFF", "0.5 0.5"))
    return seeds


SCENES = {
    "empty.json": {},
    "demo.json": {
        "camera": {"eye": [1.2, 1.6, 4.6], "look_at": [0, 0.75, 0], "up": [0, 1, 0], "fov": 38},
        "background": [0.04, 0.05, 0.09], "ambient_light": [1, 1, 1],
        "meshes": [{"file": "elephant.off",
                    "transform": {"scale": 1.6, "rotate": {"axis": [0, 1, 0], "degrees": 25},
                                  "translate": [-0.1, 0.8, 0]},
                    "material": {"color": [0.55, 0.55, 0.6], "specular": 0.25, "shininess": 24},
                    "vertex_colors": [[1, 0, 0], [0, 1, 0]]}],
        "spheres": [{"center": [1.25, 0.45, 0.7], "radius": 0.45,
                     "material": {"color": [0.15, 0.35, 0.85], "ambient": 0.1, "diffuse": 0.8,
                                  "specular": 0.7, "shininess": 80}}],
        "planes": [{"normal": [0, 1, 0], "point": [0, 0, 0],
                    "material": {"checker": {"color": [0.25, 0.27, 0.3], "scale": 2}}},
                   {"normal": [0, 0, 1], "d": 3}],
        "polygons": [{"vertices": [[-1.1, 2.0, -1.3], [-1.28, 1.49, -1.3], [-1.81, 1.48, -1.3]]}],
        "lights": [{"position": [3, 5, 4], "intensity": 0.9},
                   {"position": [-4, 3, 2.5], "color": [0.8, 0.85, 1.0], "intensity": 0.35}]},
    "matrix.json": {"meshes": [{"file": "/abs/m.obj", "transform": {
        "matrix": [[1, 0, 0, 1], [0, 2, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}},
        {"file": "b.ply", "transform": {"matrix": [[0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 5]],
                                        }},
        {"file": "c.stl", "transform": {"scale": [1, 2, 3], "rotate": [
            {"axis": [1, 0, 0], "degrees": 90}, {"axis": [0, 0, 1], "degrees": -45}]}}]},
    "refused-key.json": {"spheres": [{"center": [0, 0, 0], "radius": 1, "colour": [1, 0, 0]}]},
    "refused-range.json": {"camera": {"fov": 180}, "lights": [{"position": [0, 0, 0], "intensity": -1}]},
}


def main():
    mesh_dir = HERE / "corpus" / "fuzz_mesh"
    mesh_dir.mkdir(parents=True, exist_ok=True)
    for name, (fmt, data) in mesh_seeds().items():
        (mesh_dir / name).write_bytes(bytes([FORMATS[fmt]]) + data)
    scene_dir = HERE / "corpus" / "fuzz_scene_file"
    scene_dir.mkdir(parents=True, exist_ok=True)
    for name, document in SCENES.items():
        (scene_dir / name).write_text(json.dumps(document, indent=1) + "\n")
    (scene_dir / "malformed.json").write_text('{"camera": {"eye": [1, 2, }\n')
    (scene_dir / "overflow.json").write_text('{"background": [1e400, 0, 0]}\n')


if __name__ == "__main__":
    main()
