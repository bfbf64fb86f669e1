"""Cubes squashed hard (issue 24): the fuzz cases' 4 x 4 x 4 Kuhn block (384
tets, interior nodes jittered), z divided by 6, 7 and 8, so that most tets are
flat against locked planar walls. Per cube: Remove Degenerate Tets and Local
Remesh (their defaults; the least of --repeat runs) against TetGen `-pq1.2`
meshing the same boundary anew: seconds, Type I-IV tets left, the worst
dihedral angle and the node count. Plain python3 with the package (no
ParaView); writes bench_squashed.md and .json to --output.

    PYTHONPATH=build/python python3 bench/bench_squashed.py --output build/bench
"""
import json
import os
import time

import numpy as np

import benchlib  # (first: it puts tools/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402
import localremesh  # noqa: E402

CUBES = [(squash, jitter) for squash in (6, 7, 8) for jitter in (0.3, 0.4)]


def rated(mesh):
    """(Type I-IV tets, worst dihedral angle) from one quality pass."""
    q = localremesh.quality(mesh)
    typed = (q["DegenerateType"] >= 1) & (q["DegenerateType"] <= 4)
    return int(np.count_nonzero(typed)), float(q["MinDihedralAngle"].min())


def least_time(stage, mesh, repeat):
    """The stage's output and its least wall time over `repeat` runs."""
    seconds = []
    for _ in range(repeat):
        start = time.perf_counter()
        out = stage(mesh)
        seconds.append(time.perf_counter() - start)
    return out, min(seconds)


def main():
    parser = benchlib.arguments(__doc__, plugin=False)
    parser.add_argument("--repeat", type=int, default=3, help="runs of each stage (the least time is kept)")
    parser.add_argument("--flip-planar-boundary", action="store_true",
                        help="the stages' FlipPlanarBoundary (planar walls flipped and split; off by default)")
    args, _ = benchlib.start(parser)
    rows = []
    for squash, jitter in CUBES:
        points, tets = meshes.jittered_block(4, squash=squash, jitter=jitter)
        cube = localremesh.Mesh(points, tets)
        row = dict(squash=squash, jitter=jitter, tets=len(tets), nodes=len(points))
        row["degenerate"], row["min"] = rated(cube)
        for name, stage in (("remove", localremesh.remove_degenerate), ("remesh", localremesh.local_remesh)):
            out, row[name + "_seconds"] = least_time(
                lambda m: stage(m, flip_planar_boundary=args.flip_planar_boundary), cube, args.repeat)
            row[name + "_left"], row[name + "_min"] = rated(out)
            row[name + "_nodes"] = len(out.points)
        t_points, t_tets, row["tetgen_seconds"] = benchlib.tetgen_on_boundary(
            points, tets, args.output, "squashed_%d_%d" % (squash, round(10 * jitter)))  # (no dot: TetGen cuts the name there)
        row["tetgen_left"], row["tetgen_min"] = rated(localremesh.Mesh(t_points, t_tets))
        row["tetgen_nodes"] = len(t_points)
        rows.append(row)
        print(row, flush=True)
    lines = ["# Squashed cubes: Remove Degenerate Tets and Local Remesh against TetGen -pq1.2 on the same boundary",
             "", "(least of %d runs; Type I-IV by Compute EE/NE Quality%s)" % (
                 args.repeat, "; FlipPlanarBoundary on" if args.flip_planar_boundary else ""), "",
             "| squash | jitter | tets | Type I-IV | min dihedral | Remove s | left | min | nodes | Local Remesh s | left "
             "| min | nodes | TetGen s | Type I-IV | min | nodes |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %d | %g | %d | %d | %.2f | %.2f | %d | %.2f | %d | %.2f | %d | %.2f | %d | %.2f | %d | %.2f | %d |" % (
            r["squash"], r["jitter"], r["tets"], r["degenerate"], r["min"], r["remove_seconds"], r["remove_left"],
            r["remove_min"], r["remove_nodes"], r["remesh_seconds"], r["remesh_left"], r["remesh_min"],
            r["remesh_nodes"], r["tetgen_seconds"], r["tetgen_left"], r["tetgen_min"], r["tetgen_nodes"]))
    benchlib.write_report(args.output, "bench_squashed.md", lines)
    with open(os.path.join(args.output, "bench_squashed.json"), "w") as f:
        json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
