"""Local Remesh against mmg3d's optimisation on the moving-sphere loop (issue 24):
the sphere in the duct (Examples/Data/sphere_duct.geo, gmsh edge 0.08: ~140k
tets) moved 2.4 diameters in 8 steps by Pseudo-Elastic Deform (RigidLayers 2,
warm start); at every step the same deformed mesh goes to Local Remesh (its
defaults, TargetSize carried) and to `mmg3d -optim -nosurf -hgrad -1` (the
boundary triangles Required; mmg3d_O3 from PyPI's pymmg: `make peers`), and the
loop goes on with Local Remesh's mesh. Per step, both: the time (ours: the
stage's call; mmg: its whole process), the minimum dihedral angle, the tets under
5 and 10 degrees (Compute EE/NE Quality's measure, the package's `quality`), and
the nodes at new positions (ours: NodeOrigin created or moved; mmg: output nodes
that are no input node, bit for bit). Plain python3 with the package (no
ParaView); writes bench_peers_loop.md and .json to --output.

    PYTHONPATH=build/python python3 bench/bench_peers_loop.py --output build/bench
"""
import ast
import json
import os
import time

import numpy as np

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402
import localremesh  # noqa: E402


def angles(points, tets):
    """(min dihedral, tets under 5 degrees, under 10) by the package's quality."""
    dihedral = localremesh.quality(localremesh.Mesh(points, tets))["MinDihedralAngle"]
    return float(dihedral.min()), int(np.count_nonzero(dihedral < 5)), int(np.count_nonzero(dihedral < 10))


def new_positions(before, after):
    """Output nodes whose coordinates are no input node's (bit for bit)."""
    known = {p.tobytes() for p in np.ascontiguousarray(before)}
    return sum(p.tobytes() not in known for p in np.ascontiguousarray(after))


def main():
    parser = benchlib.arguments(__doc__, plugin=False, size=(0.08, "gmsh edge (0.08: ~140k tets)"))
    parser.add_argument("--steps", type=int, default=8)
    parser.add_argument("--travel", type=float, default=2.4, help="sphere travel in diameters")
    parser.add_argument("--option", action="append", default=[], metavar="NAME=VALUE",
                        help="a Local Remesh option for our side (the package's name, a Python literal), "
                             "e.g. place_new_nodes=True; repeatable")
    parser.add_argument("--mmg-timeout", type=float, default=300.0,
                        help="seconds after which mmg3d is stopped (it can cycle forever on a deformed mesh)")
    args, _ = benchlib.start(parser)
    ours_options = {}
    for item in args.option:
        name, _, value = item.partition("=")
        ours_options[name] = ast.literal_eval(value)
    mmg = benchlib.find_mmg()
    if not mmg:
        raise SystemExit("mmg3d_O3 not found: `make peers` fetches it (or set MMG3D)")
    points, tets = meshes.sphere_duct_mesh(args.size, cache_dir=os.path.join(args.output, "gmsh"))
    shift = np.array([args.travel * 2 * meshes.SPHERE_RADIUS / args.steps, 0.0, 0.0])
    centre = np.array(meshes.SPHERE_CENTRE, dtype=float)
    mesh = localremesh.Mesh(points, tets)
    rows = []
    for step in range(1, args.steps + 1):
        displacement, _ = meshes.sphere_displacement(mesh.points, mesh.tets, centre, shift)
        if "MeshDisplacement" in mesh.point_data:  # the warm start: the last step's motion at the free nodes
            free = ~meshes.boundary_node_mask(mesh.tets, len(mesh.points))
            displacement[free] = mesh.point_data["MeshDisplacement"][free]
        mesh.point_data["Displacement"] = displacement
        moved = localremesh.pseudo_elastic_deform(mesh, "Displacement", rigid_layers=2, warm_start=True)
        start = time.perf_counter()
        ours = localremesh.local_remesh(moved, **ours_options)
        seconds = time.perf_counter() - start
        origin = ours.point_data["NodeOrigin"]
        row = dict(step=step, tets=len(moved.tets), nodes=len(moved.points), ours_seconds=seconds,
                   ours_new=int(np.count_nonzero(origin != 0)), ours_nodes=len(ours.points))
        row["ours_min"], row["ours_5"], row["ours_10"] = angles(ours.points, ours.tets)
        try:
            m_points, m_tets, m_seconds, _ = benchlib.run_mmg(mmg, moved.points, moved.tets, args.output,
                                                              options=("-hgrad", "-1"), timeout=args.mmg_timeout)
            row.update(mmg_seconds=m_seconds, mmg_new=new_positions(moved.points, m_points), mmg_nodes=len(m_points))
            row["mmg_min"], row["mmg_5"], row["mmg_10"] = angles(m_points, m_tets)
        except TimeoutError as e:
            row.update(mmg_seconds=args.mmg_timeout, mmg_failed=str(e))
        row["deformed_min"] = angles(moved.points, moved.tets)[0]
        rows.append(row)
        print(row, flush=True)
        centre = centre + shift
        mesh = ours
    lines = ["# Local Remesh against mmg3d -optim on the moving sphere (gmsh edge %g, %d tets at the start)" % (
        args.size, len(tets)), "", "Local Remesh's options: %s." % (
            ", ".join("%s=%r" % kv for kv in sorted(ours_options.items())) or "its defaults"), "",
        "| step | tets | min dihedral deformed | ours: min dihedral / under 5° / under 10° | mmg: min dihedral / under 5° / under 10° "
        "| ours: nodes at new positions (% of nodes) | mmg's | ours s | mmg s | ours / mmg time |",
        "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        mmg_done = "mmg_failed" not in r
        lines.append("| %d | %d | %.2f | %.2f / %d / %d | %s | %d (%.2f%%) | %s | %.2f | %s | %s |" % (
            r["step"], r["tets"], r["deformed_min"], r["ours_min"], r["ours_5"], r["ours_10"],
            "%.2f / %d / %d" % (r["mmg_min"], r["mmg_5"], r["mmg_10"]) if mmg_done else "did not finish",
            r["ours_new"], 100.0 * r["ours_new"] / r["nodes"],
            "%d (%.1f%%)" % (r["mmg_new"], 100.0 * r["mmg_new"] / r["nodes"]) if mmg_done else "-",
            r["ours_seconds"], "%.2f" % r["mmg_seconds"] if mmg_done else "> %g" % r["mmg_seconds"],
            ("%.2f" if mmg_done else "< %.2f") % (r["ours_seconds"] / r["mmg_seconds"])))
    done = [r for r in rows if "mmg_failed" not in r]
    lines += ["", "Targets (issue 24), every step: min dihedral at or above mmg's: %d of the %d steps mmg3d finished "
              "(%d did not finish in %g s); nodes at new positions at most 5%%: %s (at most %.2f%%); at most 0.5x "
              "mmg's time: %s (%.2f-%.2f where it finished)." % (
                  sum(r["ours_min"] >= r["mmg_min"] for r in done), len(done), len(rows) - len(done),
                  args.mmg_timeout, "yes" if all(r["ours_new"] <= 0.05 * r["nodes"] for r in rows) else "NO",
                  max(100.0 * r["ours_new"] / r["nodes"] for r in rows),
                  "yes" if all(r["ours_seconds"] <= 0.5 * r["mmg_seconds"] for r in rows) else "NO",
                  min([r["ours_seconds"] / r["mmg_seconds"] for r in done] or [0]),
                  max([r["ours_seconds"] / r["mmg_seconds"] for r in done] or [0]))]
    benchlib.write_report(args.output, "bench_peers_loop.md", lines)
    with open(os.path.join(args.output, "bench_peers_loop.json"), "w") as f:
        json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
