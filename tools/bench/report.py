#!/usr/bin/env python3
"""Markdown tables from raykit-kernel-bench's Google Benchmark JSON (python3 stdlib only).

    report.py kernels.json

Benchmark names are <primitive>/<workload>/<precision>/<method> (kernel_bench.cpp). With
--benchmark_repetitions the median aggregate is used, else the single run. Every ratio is
taken within the one JSON file, i.e. one run on one machine:

  ns per test (ratio to the anchor)  anchor: textbook Möller–Trumbore for triangles, the
                                     primitive's plain method otherwise (naive, projected)
  ratio to raykit moller_trumbore    triangles
  speed-up over CGAL Epick           Epick do_intersect time / method time, same cases
  targets                            watertight <= 1.1x MT, exact <= 1.3x MT (bunny camera),
                                     every raykit method >= 30x faster than Epick
"""
import json
import sys
from collections import OrderedDict

ANCHOR = {"triangle": "textbook_moller_trumbore", "sphere": "naive", "plane": "naive", "polygon": "projected"}
EPICK = "cgal_epick_do_intersect"
BASELINES = {"textbook_moller_trumbore", "glm_intersectRayTriangle", EPICK, "cgal_epeck_intersection"}
PRIMITIVES = ["triangle", "sphere", "plane", "polygon"]


def fail(message):
    sys.exit(f"report.py: {message}")


def load(path):
    """{(primitive, workload, precision, method): (ns_per_test, hit_fraction)} in file order."""
    try:
        with open(path, encoding="utf-8") as file:
            document = json.load(file)
    except (OSError, json.JSONDecodeError) as error:
        fail(f"{path}: {error}")
    entries = document.get("benchmarks")
    if not isinstance(entries, list) or not entries:
        fail(f"{path}: no benchmarks in the JSON (was it written by --benchmark_out?)")
    aggregated = any(entry.get("run_type") == "aggregate" for entry in entries)
    results = OrderedDict()
    for entry in entries:
        if aggregated and entry.get("aggregate_name") != "median":
            continue
        name = entry.get("run_name", entry.get("name", ""))
        parts = name.split("/")
        if len(parts) < 4 or "ns_per_test" not in entry:
            fail(f"{path}: unexpected benchmark {name!r} (not <primitive>/<workload>/<precision>/<method>)")
        key = (parts[0], "/".join(parts[1:-2]), parts[-2], parts[-1])
        results[key] = (float(entry["ns_per_test"]), float(entry.get("hit_fraction", float("nan"))))
    return document.get("context", {}), results


def ordered(values):
    return list(OrderedDict.fromkeys(values))


def number(ns):
    return f"{ns:.0f}" if ns >= 100 else f"{ns:.1f}"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] + ["---:"] * (len(header) - 1)) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def ratio(value, anchor):
    return f"{value / anchor:.2f}×" if anchor else "–"


def primitive_tables(results, primitive):
    keys = [key for key in results if key[0] == primitive]
    if not keys:
        return []
    workloads = ordered(key[1] for key in keys)
    precisions = ordered(key[2] for key in keys)
    methods = ordered(key[3] for key in keys)
    anchor = ANCHOR[primitive]
    out = []
    for precision in precisions:
        rows = []
        for method in methods:
            row = [method]
            for workload in workloads:
                measured = results.get((primitive, workload, precision, method))
                reference = results.get((primitive, workload, precision, anchor))
                if measured is None:
                    row.append("–")
                else:
                    row.append(f"{number(measured[0])} ({ratio(measured[0], reference[0] if reference else 0)})")
            rows.append(row)
        judge = "exact" if "exact" in methods else methods[-1]
        hits = [f"{results[(primitive, w, precision, judge)][1]:.2f}"
                if (primitive, w, precision, judge) in results else "–" for w in workloads]
        out.append(f"**{primitive}, {precision}: ns per test (ratio to {anchor})**\n\n"
                   + table(["method"] + workloads, rows + [[f"hit fraction ({judge})"] + hits]))
    if primitive == "triangle":
        for precision in precisions:
            rows = []
            for method in methods:
                if method in BASELINES and method != "textbook_moller_trumbore":
                    continue
                row = [method]
                for workload in workloads:
                    measured = results.get((primitive, workload, precision, method))
                    reference = results.get((primitive, workload, precision, "moller_trumbore"))
                    row.append(ratio(measured[0], reference[0]) if measured and reference else "–")
                rows.append(row)
            out.append(f"**triangle, {precision}: ratio to raykit's moller_trumbore**\n\n"
                       + table(["method"] + workloads, rows))
    columns = [(w, p) for p in precisions for w in workloads]
    rows = []
    for method in methods:
        if method == EPICK:
            continue
        row = [method]
        for workload, precision in columns:
            measured = results.get((primitive, workload, precision, method))
            epick = results.get((primitive, workload, precision, EPICK))
            row.append(f"{epick[0] / measured[0]:.1f}×" if measured and epick else "–")
        rows.append(row)
    out.append(f"**{primitive}: speed-up over CGAL Epick do_intersect (Epick ns / method ns)**\n\n"
               + table(["method"] + [f"{w} {p}" for w, p in columns], rows))
    return out


def targets(results):
    rows = []
    for precision in ordered(key[2] for key in results):
        camera = {key[3]: value[0] for key, value in results.items()
                  if key[0] == "triangle" and key[1] == "camera" and key[2] == precision}
        for method, limit in (("watertight", 1.1), ("exact", 1.3), ("exact_half_open", 1.3)):
            for anchor in ("textbook_moller_trumbore", "moller_trumbore"):
                if method in camera and anchor in camera:
                    value = camera[method] / camera[anchor]
                    rows.append([f"triangle {method} / {anchor}, bunny camera, {precision}", f"≤ {limit}×",
                                 f"{value:.2f}×", "met" if value <= limit else "missed"])
    worst = OrderedDict()
    for (primitive, workload, precision, method), value in results.items():
        epick = results.get((primitive, workload, precision, EPICK))
        if method in BASELINES or method.startswith("proposal_") or epick is None:
            continue
        speedup = epick[0] / value[0]
        name = f"{primitive} {method}"
        if name not in worst or speedup < worst[name][0]:
            worst[name] = (speedup, f"{workload} {precision}")
    for name, (speedup, where) in worst.items():
        rows.append([f"{name} vs Epick, worst workload ({where})", "≥ 30×", f"{speedup:.1f}×",
                     "met" if speedup >= 30 else "missed"])
    return "**Targets**\n\n" + table(["measure", "target", "measured", ""], rows)


def main():
    if len(sys.argv) != 2:
        fail("usage: report.py <raykit-kernel-bench JSON output>")
    context, results = load(sys.argv[1])
    print(f"Machine: {context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz, "
          f"{context.get('host_name', '?')}, {context.get('date', '?')}; "
          f"library build type {context.get('library_build_type', '?')}\n")
    for primitive in PRIMITIVES:
        for block in primitive_tables(results, primitive):
            print(block + "\n")
    print(targets(results))


if __name__ == "__main__":
    main()
