"""Benchmark: Reconnect (DP Flips) against TetGen's flips-only optimisation
(and mmg3d's swaps-only mode when its binary is available), on the same
deformed meshes, in one run. Quality of every result is measured with our
Compute EE/NE Quality, so all are judged by the same code.

    pvpython bench/bench_reconnect.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so

TetGen 1.5 (Debian): `tetgen -rq -S0 -O9/1 -o/120` reconstructs the mesh, and
with -q -S0 only optimises it (flips; -O does nothing without -q, -S0 stops -q
from adding points). A .face file gives each boundary triangle its own marker,
otherwise TetGen 2-2 flips coplanar boundary faces.
mmg3d (PyPI pymmg's mmg3d_O3; `make bench` fetches it into build/peers):
`-optim -nomove -noinsert -nosurf -nofem`, swaps only, boundary triangles
Required.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import time

import numpy as np

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

def quality(points, tets):
    """Min/max dihedral, min SF, counts below EAS 0.1-0.4, inverted and of Type I-IV, by our quality filter."""
    src = benchlib.pipeline.producer(meshes.to_unstructured_grid(points, tets))
    q = simple.ComputeEENEQuality(Input=src)
    data = servermanager.Fetch(q)
    cd = data.GetCellData()
    eas = vtk_to_numpy(cd.GetArray("EAS"))
    result = {"tets": int(len(tets)),
              "min_dihedral": float(vtk_to_numpy(cd.GetArray("MinDihedralAngle")).min()),
              "max_dihedral": float(vtk_to_numpy(cd.GetArray("MaxDihedralAngle")).max()),
              "min_SF": float(vtk_to_numpy(cd.GetArray("SF")).min()),
              "inverted": int(np.count_nonzero(vtk_to_numpy(cd.GetArray("DegenerateType")) == 5)),
              "types": [int(np.count_nonzero(vtk_to_numpy(cd.GetArray("DegenerateType")) == k))
                        for k in (1, 2, 3, 4)]}
    for t in (0.1, 0.2, 0.3, 0.4):
        result["EAS<%.1f" % t] = int(np.count_nonzero(eas < t))
    simple.Delete(q)
    simple.Delete(src)
    return result


def run_ours(points, tets):
    src = benchlib.pipeline.producer(meshes.to_unstructured_grid(points, tets))
    r = simple.ReconnectDPFlips(Input=src)
    start = time.perf_counter()
    r.UpdatePipeline()
    seconds = time.perf_counter() - start
    out = servermanager.Fetch(r)
    conn = benchlib.pipeline.tets_of(out)
    simple.Delete(r)
    simple.Delete(src)
    return conn, seconds


def write_tetgen(points, tets, base):
    with open(base + ".node", "w") as f:
        f.write("%d 3 0 0\n" % len(points))
        for i, p in enumerate(points):
            f.write("%d %.17g %.17g %.17g\n" % (i + 1, p[0], p[1], p[2]))
    with open(base + ".ele", "w") as f:
        f.write("%d 4 0\n" % len(tets))
        for i, t in enumerate(tets + 1):
            f.write("%d %d %d %d %d\n" % (i + 1, t[0], t[1], t[2], t[3]))
    faces = meshes.boundary_faces(tets) + 1
    with open(base + ".face", "w") as f:
        f.write("%d 1\n" % len(faces))
        for i, t in enumerate(faces):
            f.write("%d %d %d %d %d\n" % (i + 1, t[0], t[1], t[2], i + 1))


def run_tetgen(points, tets, work):
    base = os.path.join(work, "mesh.1")
    write_tetgen(points, tets, base)
    seconds, peak, log = benchlib.run_measured(["tetgen", "-rq", "-S0", "-O9/1", "-o/120", "-V", base])
    optimisation = float(re.search(r"Optimization seconds:\s+([0-9.eE+-]+)", log).group(1))
    out_points, out_tets = meshes.read_tetgen(os.path.join(work, "mesh.2"))
    return out_points, out_tets, seconds, peak, optimisation


def memory_in_child(script, args, deformation):
    """The peak memory of our stage above its loaded input, measured by `script
    --child deformation` in a fresh process (so that it cannot reuse memory
    freed by what ran before)."""
    out = subprocess.run(["pvpython", os.path.abspath(script), "--plugin", args.plugin, "--output",
                          args.output, "--size", str(args.size), "--backend", args.backend,
                          "--child", deformation], capture_output=True, text=True, check=True,
                         # fixed mmap threshold: big arrays get fresh pages, not
                         # memory that loading the mesh freed
                         env=dict(os.environ, MALLOC_MMAP_THRESHOLD_="65536")).stdout
    return json.loads(out.strip().splitlines()[-1])


def child(args, stage):
    """In the child: prints the peak memory of stage(source).UpdatePipeline()."""
    points, tets = meshes.cube_mesh(args.size, args.child, args.output)
    grid = meshes.to_unstructured_grid(points, tets)
    src = benchlib.pipeline.producer(grid)
    del points, tets
    input_mib = grid.GetActualMemorySize() / 1024.0
    result = benchlib.peak_extra_mib(stage(src).UpdatePipeline)
    result["input_mib"] = input_mib
    print(json.dumps(result))


def main():
    parser = benchlib.arguments(__doc__, size=(0.035, "gmsh edge (0.035: ~107k tets)"),
                                backend="vtkSMPTools backend for ours")
    parser.add_argument("--deformations", default="compress,stretch,shear")
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args, _ = benchlib.start(parser)
    if args.child:
        return child(args, lambda src: simple.ReconnectDPFlips(Input=src))
    have_tetgen = shutil.which("tetgen") is not None
    mmg = benchlib.find_mmg()

    rows = []
    for deformation in args.deformations.split(","):
        points, tets = meshes.cube_mesh(args.size, deformation, args.output)
        rows.append(("input", deformation, quality(points, tets), None, None))
        ours, seconds = run_ours(points, tets)
        memory = memory_in_child(__file__, args, deformation)
        result = quality(points, ours)
        result.update(memory)
        rows.append(("ReconnectDPFlips", deformation, result, seconds, memory["extra_mib"]))
        if have_tetgen:
            tg_points, tg_tets, wall, peak, optimisation = run_tetgen(points, tets, args.output)
            result = quality(tg_points, tg_tets)
            result["tetgen_optimization_s"] = optimisation
            result["points_changed"] = int(len(tg_points) != len(points) or
                                           not np.array_equal(tg_points, points))
            rows.append(("TetGen -rq -S0 -O9/1", deformation, result, wall, peak))
        if mmg:
            mmg_points, mmg_tets, seconds, peak = benchlib.run_mmg(mmg, points, tets, args.output)
            rows.append(("mmg3d -optim -nomove -noinsert", deformation,
                         quality(mmg_points, mmg_tets), seconds, peak))

    lines = ["# Reconnection: ours vs TetGen flips only (gmsh cube, edge %g)" % args.size, "",
             "| mesh | tool | tets | min dihedral | max dihedral | min SF | EAS<0.1 | <0.2 | <0.3 | <0.4 "
             "| seconds | ours / TetGen | MiB |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for deformation in args.deformations.split(","):
        mine = [r for r in rows if r[1] == deformation]
        ours_s = next(r[3] for r in mine if r[0] == "ReconnectDPFlips")
        tetgen_s = next((r[3] for r in mine if r[0].startswith("TetGen")), None)
        for tool, _, q, seconds, mib in mine:
            ratio = ""
            if tool == "ReconnectDPFlips" and tetgen_s:
                ratio = "%.2f" % (ours_s / tetgen_s)
            if tool == "ReconnectDPFlips":
                ratio += " (input grid %.1f MiB, %.1fx)" % (q["input_mib"], mib / q["input_mib"])
            lines.append("| %s | %s | %d | %.2f | %.2f | %.3f | %d | %d | %d | %d | %s | %s | %s |" % (
                deformation, tool, q["tets"], q["min_dihedral"], q["max_dihedral"], q["min_SF"],
                q["EAS<0.1"], q["EAS<0.2"], q["EAS<0.3"], q["EAS<0.4"],
                "" if seconds is None else "%.2f" % seconds, ratio, "" if mib is None else "%.1f" % mib))
    lines += ["", "TetGen and mmg3d seconds are the wall time of their process (TetGen's own "
              "'Optimization seconds' are in bench_reconnect.json); ours are the filter's "
              "execution with the %s SMP backend (%d cores). MiB: for ours the peak memory above "
              "the loaded input (output included, measured in a fresh process), for the peers the "
              "peak resident size of their whole process (which reads the input from files)."
              % (args.backend, os.cpu_count())]
    text = "\n".join(lines) + "\n"
    print(text)
    with open(os.path.join(args.output, "bench_reconnect.md"), "w") as f:
        f.write(text)
    with open(os.path.join(args.output, "bench_reconnect.json"), "w") as f:
        json.dump([{"tool": r[0], "mesh": r[1], "quality": r[2], "seconds": r[3], "mib": r[4]}
                   for r in rows], f, indent=2)


if __name__ == "__main__":
    main()
