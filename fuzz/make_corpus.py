#!/usr/bin/env python3
"""Writes the seed corpora fuzz/corpus/<target>/: one input per family and precision (the
first byte picks them, see fuzz_support.hpp's read_header; the rest are fixed pseudo-random
parameter bytes), plus the peer cases of the tests stored as "raw" inputs (every scalar of
the case bit for bit, big-endian, in the order of fuzz_support.hpp's scalars()).

Run from anywhere: python3 fuzz/make_corpus.py. Deterministic, so re-running changes nothing
unless the families change. Crashes found by a campaign are added by hand (fuzz/README.md).
"""
import hashlib
import pathlib
import struct

HERE = pathlib.Path(__file__).resolve().parent
INF = float("inf")

# family names in the order of the enums in fuzz_support.hpp
TRIANGLE = ["raw", "generic", "grazing-coplanar", "parallel", "behind-origin", "edge", "vertex",
            "origin-on-surface", "degenerate", "extreme", "special", "shared-edge-pair"]
SPHERE = ["raw", "generic", "tangent", "behind-origin", "origin-on-surface", "far",
          "extreme-degenerate", "special"]
PLANE = ["raw", "generic", "parallel-in-plane", "behind-origin", "origin-on-surface", "extreme",
         "special"]
POLYGON = ["raw", "generic", "edge-vertex", "coplanar", "behind-origin", "degenerate", "special"]


def parameter_bytes(label, size=160):
    out = b""
    counter = 0
    while len(out) < size:
        out += hashlib.sha256(f"{label}/{counter}".encode()).digest()
        counter += 1
    return out[:size]


def raw(first_byte, values, use_double):
    fmt = ">d" if use_double else ">f"
    return bytes([first_byte]) + b"".join(struct.pack(fmt, v) for v in values)


def write(target, name, data):
    directory = HERE / "corpus" / target
    directory.mkdir(parents=True, exist_ok=True)
    (directory / name).write_bytes(data)


def families(target, names, selector=lambda family: family):
    for family, family_name in enumerate(names):
        for use_double in (False, True):
            precision = "double" if use_double else "float"
            first = (selector(family) << 1) | int(use_double)
            write(target, f"{family_name}-{precision}",
                  bytes([first]) + parameter_bytes(f"{target}/{family_name}/{precision}"))


# tests/triangle/exact_test.cpp, "exact barycentrics with subnormal edge functions" (double)
H = float.fromhex
TRIANGLE_REGRESSIONS = [
    [H("0x1.619b41ffffffdp+3"), H("0x1.d74b4dcp+2"), H("0x1.31d4aap-1"), H("-0x1.8p-1"), H("-0x1p-1"), H("0x0.0000000000006p-1022"),
     0, H("0x1.c7fe2777b10e6p-2"),
     H("-0x1.3992f8p+1"), H("-0x1.a2d2c9p+0"), H("0x1.31d4aap-1"), H("0x1.16cda1p+4"), H("0x1.0fd2d37p+4"), H("0x1.31d4aap-1"),
     H("0x1.3d9b42p+3"), H("0x1.e969b8p-3"), H("0x1.31d4aap-1")],
    [H("0x1.72793p-1"), H("0x1.488878p-3"), H("0x1.bf00928p+1"), H("-0x0.0000000000003p-1022"), 0, H("-0x1.ep+1"), -INF, INF,
     H("-0x1.20d86dp+3"), H("-0x1.32ddde2p+3"), H("-0x1.1c3fdb6p+3"), H("0x1.5c9e4cp+1"), H("0x1.1488878p+1"), H("0x1.cf80494p+2"),
     H("0x1.4e4f26p+2"), H("0x1.2a4443cp+2"), H("0x1.4f80494p+2")],
]
# README's example (tests/readme_example.cpp): t = 5, barycentrics (0.5, 0.25, 0.25); t = 4
README_TRIANGLE = [0.25, 0.25, -5, 0, 0, 1, 0, INF, 0, 0, 0, 1, 0, 0, 0, 1, 0]
README_SPHERE = [0, 0, -5, 0, 0, 1, 0, INF, 0, 0, 0, 1]


def main():
    families("fuzz_triangle", TRIANGLE)
    for index, case in enumerate(TRIANGLE_REGRESSIONS):
        write("fuzz_triangle", f"regression-subnormal-edge-functions-{index}", raw(0x01, case, True))
    for use_double in (False, True):
        precision = "double" if use_double else "float"
        write("fuzz_triangle", f"readme-example-{precision}", raw(int(use_double), README_TRIANGLE, use_double))
        write("fuzz_sphere", f"readme-example-{precision}", raw(int(use_double), README_SPHERE, use_double))
    families("fuzz_sphere", SPHERE)
    families("fuzz_plane", PLANE)
    families("fuzz_polygon", POLYGON)
    # fuzz_oracle: selector = primitive + 4 * family; one precision per family, alternating
    for primitive, names in enumerate([TRIANGLE[:-1], SPHERE, PLANE, POLYGON]):
        kind = ["triangle", "sphere", "plane", "polygon"][primitive]
        for family, family_name in enumerate(names):
            use_double = (family + primitive) % 2 == 1
            first = ((primitive + 4 * family) << 1) | int(use_double)
            write("fuzz_oracle", f"{kind}-{family_name}-{'double' if use_double else 'float'}",
                  bytes([first]) + parameter_bytes(f"fuzz_oracle/{kind}/{family_name}"))
    for index, case in enumerate(TRIANGLE_REGRESSIONS):
        write("fuzz_oracle", f"triangle-regression-subnormal-edge-functions-{index}", raw(0x01, case, True))


if __name__ == "__main__":
    main()
