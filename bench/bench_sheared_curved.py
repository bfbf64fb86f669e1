"""Heavily sheared curved-domain meshes (issue 24): a torus, a tube and a
sphere shell (gmsh's OpenCASCADE kernel, meshed by gmsh at run time), each
sheared as in the paper's section 3.2 (z += 1.5 y, scaled to the box's extents),
then Local Remesh (its defaults, the target size from the sheared mesh itself)
against TetGen `-pq1.2` meshing the same sheared boundary from scratch. Per
mesh: the time of both (ours: the stage's call; TetGen: its whole process), the
worst dihedral angle, degenerate tets with an interior node left, and the node
count against the input's. Plain python3 with the package (no ParaView); writes
bench_sheared_curved.md and .json to --output.

    PYTHONPATH=build/python python3 bench/bench_sheared_curved.py --output build/bench
"""
import json
import os
import time

import numpy as np

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402
import localremesh  # noqa: E402

# OpenCASCADE solids, unit-ish size; {size} is gmsh's element size
SHAPES = {
    "torus": 'SetFactory("OpenCASCADE");\nTorus(1) = {0, 0, 0, 1.0, 0.35};\n',
    "tube": 'SetFactory("OpenCASCADE");\nCylinder(1) = {0, 0, 0, 0, 0, 2.0, 0.5};\n'
            'Cylinder(2) = {0, 0, -0.1, 0, 0, 2.2, 0.35};\nBooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};\n',
    "sphere_shell": 'SetFactory("OpenCASCADE");\nSphere(1) = {0, 0, 0, 1.0};\nSphere(2) = {0, 0, 0, 0.6};\n'
                    'BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};\n',
}


def mesh_shape(name, size, folder):
    geo = SHAPES[name] + "Mesh.MeshSizeMax = {size};\nMesh.MeshSizeMin = {size};\n".format(size=size)
    return meshes.cached_msh("%s_%g.msh" % (name, size), geo, folder)


def shear(points):
    """Section 3.2's z += 1.5 y, with y and z scaled to the box so that any shape shears alike."""
    low, high = points.min(axis=0), points.max(axis=0)
    p = points.copy()
    p[:, 2] += 1.5 * (p[:, 1] - low[1]) / (high[1] - low[1]) * (high[2] - low[2])
    return p


def quality_of(mesh):
    """(worst dihedral angle, Type I-IV tets with a node off the boundary), from one quality pass."""
    q = localremesh.quality(mesh)
    typed = (q["DegenerateType"] >= 1) & (q["DegenerateType"] <= 4)
    boundary = meshes.boundary_node_mask(mesh.tets, len(mesh.points))
    return float(q["MinDihedralAngle"].min()), int(np.count_nonzero(typed & ~np.all(boundary[mesh.tets], axis=1)))


def main():
    parser = benchlib.arguments(__doc__, plugin=False, size=(0.1, "gmsh element size"))
    parser.add_argument("--shapes", default=",".join(SHAPES), help="of " + ", ".join(SHAPES))
    args, _ = benchlib.start(parser)
    rows = []
    for name in args.shapes.split(","):
        points, tets = mesh_shape(name, args.size, os.path.join(args.output, "gmsh"))
        sheared = localremesh.Mesh(shear(points), tets)
        start = time.perf_counter()
        ours = localremesh.local_remesh(sheared)
        seconds = time.perf_counter() - start
        t_points, t_tets, t_seconds = benchlib.tetgen_on_boundary(sheared.points, tets, args.output, name)
        row = dict(shape=name, tets=len(tets), nodes=len(points), ours_seconds=seconds, ours_nodes=len(ours.points),
                   polished=ours.summary["Polished"]["Tets"], tetgen_seconds=t_seconds, tetgen_nodes=len(t_points))
        row["sheared_min"], row["degenerate_before"] = quality_of(sheared)
        row["ours_min"], row["ours_left"] = quality_of(ours)
        row["tetgen_min"], row["tetgen_left"] = quality_of(localremesh.Mesh(t_points, t_tets))
        rows.append(row)
        print(row, flush=True)
    lines = ["# Sheared curved meshes: Local Remesh against TetGen -pq1.2 on the same boundary (gmsh size %g)"
             % args.size, "",
             "| shape | tets | nodes | min dihedral sheared | degenerate with an interior node | ours s | ours nodes (change) "
             "| ours min dihedral | ours degenerate left | TetGen s | TetGen nodes | TetGen min dihedral "
             "| TetGen degenerate | ours / TetGen time |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %s | %d | %d | %.2f | %d | %.2f | %d (%+.1f%%) | %.2f | %d | %.2f | %d | %.2f | %d | %.2f |" % (
            r["shape"], r["tets"], r["nodes"], r["sheared_min"], r["degenerate_before"], r["ours_seconds"],
            r["ours_nodes"], 100.0 * (r["ours_nodes"] - r["nodes"]) / r["nodes"], r["ours_min"], r["ours_left"],
            r["tetgen_seconds"], r["tetgen_nodes"], r["tetgen_min"], r["tetgen_left"],
            r["ours_seconds"] / r["tetgen_seconds"]))
    benchlib.write_report(args.output, "bench_sheared_curved.md", lines)
    with open(os.path.join(args.output, "bench_sheared_curved.json"), "w") as f:
        json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
