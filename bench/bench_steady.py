"""Benchmark: the steady state of a loop at scale. The sheared gmsh cube
(~1M tets at the default size) is repaired once (Reconnect, then Remove
Degenerate Tets), then repaired again: nothing is left to gain, so the second
repair should cost little beside one Compute EE/NE Quality pass over the same
mesh (issue 11's target: both stages at most 3x that pass). All in one run, in
this pvpython process; the first repair is timed too.

    pvpython bench/bench_steady.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so
"""
import datetime
import os

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.vtkCommonCore import vtkSMPTools  # noqa: E402


def main():
    parser = benchlib.arguments(__doc__, size=(0.0165, "gmsh edge (0.0165: ~1M tets)"), backend="vtkSMPTools backend")
    args, _ = benchlib.start(parser)
    points, tets = meshes.cube_mesh(args.size, "shear", os.path.join(args.output, "cache"))
    deformed = meshes.to_unstructured_grid(points, tets)

    # the yardstick: the quality pass itself, without the conformity check
    # (added after issue 11 set the target; it matches every face)
    quality = lambda s: simple.ComputeEENEQuality(Input=s, CheckConformity=0)  # noqa: E731
    reconnect = lambda s: simple.ReconnectDPFlips(Input=s)  # noqa: E731
    remove = lambda s: simple.RemoveDegenerateTets(Input=s)  # noqa: E731
    rows = []
    _, q0 = benchlib.timed(quality, deformed)
    r1, t_r1 = benchlib.timed(reconnect, deformed)
    m1, t_m1 = benchlib.timed(remove, r1)
    _, q1 = benchlib.timed(quality, m1)
    r2, t_r2 = benchlib.timed(reconnect, m1)
    m2, t_m2 = benchlib.timed(remove, r2)
    _, q2 = benchlib.timed(quality, m2)
    r3, t_r3 = benchlib.timed(reconnect, m2)
    m3, t_m3 = benchlib.timed(remove, r3)
    changes = m2.GetFieldData().GetArray("NodeChanges").GetTuple(0)
    rows.append(("first repair (deformed cube)", q0, t_r1, t_m1))
    rows.append(("second repair (already repaired)", q1, t_r2, t_m2))
    rows.append(("third repair", q2, t_r3, t_m3))
    lines = ["# The steady state at scale: repairing an already repaired mesh", "",
             "Command: `pvpython bench/bench_steady.py --plugin ... --size %g` (%s UTC, vtkSMPTools backend %s, %d cores)"
             % (args.size, datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), vtkSMPTools.GetBackend(),
                os.cpu_count()), "",
             "Sheared gmsh cube: %d tets, %d nodes." % (deformed.GetNumberOfCells(), deformed.GetNumberOfPoints()), "",
             "| repair | quality pass s | Reconnect s | Remove s | both / quality pass |", "|---|---|---|---|---|"]
    for name, q, r, m in rows:
        lines.append("| %s | %.2f | %.2f | %.2f | %.1f |" % (name, q, r, m, (r + m) / q))
    lines += ["", "Second repair: nodes moved / created / deleted %d / %d / %d; tets %d -> %d." % (
        changes[0], changes[1], changes[2], m1.GetNumberOfCells(), m2.GetNumberOfCells()),
        "Third repair: tets %d -> %d." % (m2.GetNumberOfCells(), m3.GetNumberOfCells()),
        "Seconds: wall time of each filter's update in this process (conversion to and from VTK included)."]
    benchlib.write_report(args.output, "bench_steady.md", lines)


if __name__ == "__main__":
    main()
