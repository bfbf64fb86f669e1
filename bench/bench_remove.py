"""Benchmark: Reconnect (DP Flips) then Remove Degenerate Tets against mmg3d's
optimisation with node moves and insertions allowed (`-optim -nosurf -nofem`,
boundary triangles Required), on the same deformed ~1M-tet cube, in one run.
Every result is measured by our Compute EE/NE Quality.

    pvpython bench/bench_remove.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so
"""
import argparse
import json
import os
import time

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402
import bench_reconnect as common  # noqa: E402
from paraview import servermanager, simple  # noqa: E402


def run_ours(points, tets):
    src = benchlib.pipeline.producer(meshes.to_unstructured_grid(points, tets))
    reconnect = simple.ReconnectDPFlips(Input=src)
    remove = simple.RemoveDegenerateTets(Input=reconnect)
    start = time.perf_counter()
    reconnect.UpdatePipeline()
    middle = time.perf_counter()
    remove.UpdatePipeline()
    end = time.perf_counter()
    out = servermanager.Fetch(remove)
    out_points, out_tets = benchlib.pipeline.points_of(out), benchlib.pipeline.tets_of(out)
    changes = out.GetFieldData().GetArray("NodeChanges").GetTuple(0)
    return out_points, out_tets, end - start, middle - start, changes


def reconnected_then_remove(src):
    """Remove Degenerate Tets on the reconnected mesh (the reconnection done first)."""
    reconnected = simple.ReconnectDPFlips(Input=src)
    reconnected.UpdatePipeline()
    return simple.RemoveDegenerateTets(Input=reconnected)


def main():
    parser = benchlib.arguments(__doc__, size=(0.0165, "gmsh edge (0.0165: ~1M tets)"), backend="vtkSMPTools backend")
    parser.add_argument("--deformations", default="shear")
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args, _ = benchlib.start(parser)
    if args.child:
        return common.child(args, reconnected_then_remove)
    mmg = benchlib.find_mmg()
    lines = ["# Reconnect + Remove Degenerate Tets vs mmg3d (gmsh cube, edge %g)" % args.size, "",
             "| mesh | tool | tets | nodes moved / created / deleted | min dihedral | max dihedral | min SF "
             "| Type I | II | III | IV | seconds | MiB |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    rows = []
    for deformation in args.deformations.split(","):
        points, tets = meshes.cube_mesh(args.size, deformation, args.output)
        q = common.quality(points, tets)
        rows.append((deformation, "input", q, "", None, None))
        out_points, out_tets, seconds, reconnect_s, changes = run_ours(points, tets)
        memory = common.memory_in_child(__file__, args, deformation)
        q = common.quality(out_points, out_tets)
        q["reconnect_s"] = reconnect_s
        q.update(memory)
        rows.append((deformation, "ours: Reconnect + Remove", q, "%d / %d / %d" % changes, seconds,
                     memory["extra_mib"]))
        if mmg:
            m_points, m_tets, m_seconds, m_peak = benchlib.run_mmg(mmg, points, tets, args.output, options=())
            q = common.quality(m_points, m_tets)
            rows.append((deformation, "mmg3d -optim (moves, inserts)", q,
                         "%d nodes out of %d in" % (len(m_points), len(points)), m_seconds, m_peak))
    for deformation, tool, q, changes, seconds, mib in rows:
        types = q["types"]
        lines.append("| %s | %s | %d | %s | %.2f | %.2f | %.3f | %d | %d | %d | %d | %s | %s |" % (
            deformation, tool, q["tets"], changes, q["min_dihedral"], q["max_dihedral"], q["min_SF"],
            types[0], types[1], types[2], types[3], "" if seconds is None else "%.1f" % seconds,
            "" if mib is None else "%.0f" % mib))
    ours = [r for r in rows if r[1].startswith("ours")]
    lines += ["", "Ours: seconds of both filters (%s; Reconnect alone: %s s); MiB: peak memory of Remove "
              "Degenerate Tets above its input (input grid %s MiB), in a fresh process. mmg3d: wall time "
              "and peak resident size of its process." % (
                  args.backend, ", ".join("%.1f" % r[2]["reconnect_s"] for r in ours),
                  ", ".join("%.1f" % r[2]["input_mib"] for r in ours))]
    text = "\n".join(lines) + "\n"
    print(text)
    with open(os.path.join(args.output, "bench_remove.md"), "w") as f:
        f.write(text)
    with open(os.path.join(args.output, "bench_remove.json"), "w") as f:
        json.dump([{"mesh": r[0], "tool": r[1], "quality": r[2], "nodes": r[3], "seconds": r[4], "mib": r[5]}
                   for r in rows], f, indent=2)


if __name__ == "__main__":
    main()
