"""The in-process loop through the Python package (issue 23): the sphere in the
duct (Examples/Data/sphere_duct.geo, gmsh edge 0.157: ~20k tets) moved along
the duct, each step localremesh.pseudo_elastic_deform then
localremesh.local_remesh on numpy arrays in this process (plain python3, no
ParaView), against:
  - the core's own time for the same two stages (the summaries' DeformSeconds and
    StageSeconds Total): what the package's conversions and copies add;
  - the whole `mmg3d -optim -nosurf -hgrad -1` process (boundary triangles
    Required) on the same deformed mesh, the peer a user would otherwise run;
and the console script's `localremesh --help` start-up. Writes bench_api.md and
bench_api.json to --output.

    python3 bench/bench_api.py --output build/bench
(the package from `pip install .`, or the build tree's build/python)
"""
import json
import os
import subprocess
import sys
import time

import numpy as np

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402
import localremesh  # noqa: E402

DIAMETER = 2 * meshes.SPHERE_RADIUS


def help_seconds(repeat=5):
    """The least wall time of `localremesh --help` (the console script; the
    module's cli when no script is on PATH)."""
    import shutil
    command = [shutil.which("localremesh")] if shutil.which("localremesh") else [sys.executable, "-m", "localremesh.cli"]
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run(command + ["--help"], check=True, capture_output=True, env=dict(
            os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(localremesh.__file__)))))
        best = min(best, time.perf_counter() - start)
    return best, " ".join(os.path.basename(c) for c in command)


def main():
    parser = benchlib.arguments(__doc__, plugin=False, size=(0.157, "gmsh edge (0.157: ~20k tets)"))
    parser.add_argument("--steps", type=int, default=8)
    parser.add_argument("--travel", type=float, default=2.4, help="sphere travel in diameters")
    args, _ = benchlib.start(parser)
    points, tets = meshes.sphere_duct_mesh(args.size, cache_dir=os.path.join(args.output, "gmsh"))
    mmg = benchlib.find_mmg()
    shift = np.array([args.travel * DIAMETER / args.steps, 0.0, 0.0])
    centre = np.array(meshes.SPHERE_CENTRE, dtype=float)
    mesh = localremesh.Mesh(points, tets)
    rows = []
    for step in range(1, args.steps + 1):
        displacement, _ = meshes.sphere_displacement(mesh.points, mesh.tets, centre, shift)
        mesh.point_data["Displacement"] = displacement
        start = time.perf_counter()
        moved = localremesh.pseudo_elastic_deform(mesh, displacement="Displacement", rigid_layers=2)
        middle = time.perf_counter()
        mesh = localremesh.local_remesh(moved)
        end = time.perf_counter()
        centre = centre + shift
        core = moved.summary["DeformSeconds"]["Seconds"] + mesh.summary["StageSeconds"]["Total"]
        row = dict(step=step, tets=len(mesh.tets), python_seconds=end - start, deform_seconds=middle - start,
                   remesh_seconds=end - middle, core_seconds=core,
                   min_dihedral=mesh.summary["MinDihedralAngle"]["After"])
        if mmg:
            m_points, m_tets, m_seconds, _ = benchlib.run_mmg(mmg, moved.points, moved.tets, args.output,
                                                              options=("-hgrad", "-1"))
            rated = localremesh.quality(localremesh.Mesh(m_points, m_tets))
            row.update(mmg_seconds=m_seconds, mmg_tets=len(m_tets),
                       mmg_min_dihedral=float(np.min(rated["MinDihedralAngle"])))
        rows.append(row)
        print(row, flush=True)
    help_s, help_command = help_seconds()
    lines = ["# The in-process loop through the Python package (sphere duct, gmsh edge %g, %d tets)" % (
        args.size, len(tets)), "",
        "| step | tets | Python API s (Deform + Local Remesh) | the core's own s | API / core | mmg3d -optim process s | API / mmg | min dihedral (mmg's) |",
        "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %d | %d | %.3f (%.3f + %.3f) | %.3f | %.2f | %s | %s | %.2f (%s) |" % (
            r["step"], r["tets"], r["python_seconds"], r["deform_seconds"], r["remesh_seconds"], r["core_seconds"],
            r["python_seconds"] / r["core_seconds"], "%.2f" % r["mmg_seconds"] if "mmg_seconds" in r else "-",
            "%.2f" % (r["python_seconds"] / r["mmg_seconds"]) if "mmg_seconds" in r else "-", r["min_dihedral"],
            "%.2f" % r["mmg_min_dihedral"] if "mmg_seconds" in r else "-"))
    ratio = [r["python_seconds"] / r["core_seconds"] for r in rows]
    lines += ["", "API / core: %.2f-%.2f (target at most 1.2)." % (min(ratio), max(ratio))]
    if mmg:
        vs = [r["python_seconds"] / r["mmg_seconds"] for r in rows]
        lines.append("API / mmg3d process: %.2f-%.2f a step, %.2f over the loop (target at most 0.2)." % (
            min(vs), max(vs), sum(r["python_seconds"] for r in rows) / sum(r["mmg_seconds"] for r in rows)))
    else:
        lines.append("mmg3d not found (make peers): no peer column.")
    lines.append("`%s --help`: %.3f s, the least of 5 (target at most 0.3 s)." % (help_command, help_s))
    benchlib.write_report(args.output, "bench_api.md", lines)
    with open(os.path.join(args.output, "bench_api.json"), "w") as f:
        json.dump(dict(rows=rows, help_seconds=help_s), f, indent=1)


if __name__ == "__main__":
    main()
