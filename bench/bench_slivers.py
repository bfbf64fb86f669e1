"""Benchmark: a raw tetrahedralisation of a CAD surface. The surface of
Examples/Data/cad_part.geo (gmsh, coarse, sized by curvature: long thin
triangles) is tetrahedralised as it is (`tetgen -pY`: no node added, so every
node is on the boundary and locked, and most bad tets can only be reconnected),
then Reconnect + Remove Degenerate Tets repair it; beside them TetGen meshes the
same surface anew with quality bounds (`tetgen -pq1.2`, the alternative a user
has). In one run: seconds, and the tets left degenerate (typed I-IV, with an
interior node, inverted) by Compute EE/NE Quality.

    pvpython bench/bench_slivers.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/bench
"""
import argparse
import datetime
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Examples"))
sys.path.insert(0, HERE)
import benchlib  # noqa: E402
import meshes  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.vtkCommonCore import vtkSMPTools  # noqa: E402

GEO = os.path.join(HERE, "..", "Examples", "Data", "cad_part.geo")


def surface_stl(folder):
    stl = os.path.join(folder, "cad_part.stl")
    subprocess.run(["gmsh", "-2", GEO, "-format", "stl", "-o", stl], check=True, capture_output=True)
    return stl


def tetgen(switches, stl, folder):
    """(points, tets, seconds) of `tetgen -<switches>Q` on the surface, in its own folder."""
    work = os.path.join(folder, "tetgen_" + switches.replace(".", "_"))
    os.makedirs(work, exist_ok=True)
    copy = os.path.join(work, "part.stl")
    with open(stl, "rb") as src, open(copy, "wb") as dst:
        dst.write(src.read())
    seconds, _, _ = benchlib.run_measured(["tetgen", "-" + switches + "Q", copy])
    points, tets = meshes.read_tetgen(os.path.join(work, "part.1"))
    return points, tets, seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--output", default="bench-output")
    parser.add_argument("--backend", default="STDThread")
    parser.add_argument("--repeat", type=int, default=5,
                        help="runs of each, taken in turn (the seconds reported are the medians)")
    args = parser.parse_args()
    folder = os.path.join(args.output, "slivers")
    os.makedirs(folder, exist_ok=True)
    simple.LoadPlugin(args.plugin, remote=False, ns=vars(simple))
    vtkSMPTools.SetBackend(args.backend)
    stl = surface_stl(folder)
    points, tets, t_raw = tetgen("pY", stl, folder)
    raw = meshes.to_unstructured_grid(points, tets)
    before = benchlib.quality_counts(raw)
    # Both, in turn, several times: on a shared machine one run of either can
    # take half again as long as the next (the results are the same each time).
    runs = {"reconnect": [], "remove": [], "tetgen": []}
    for _ in range(max(1, args.repeat)):
        reconnected, t_r = benchlib.timed(simple.ReconnectDPFlips, raw)
        out, t_m = benchlib.timed(simple.RemoveDegenerateTets, reconnected)
        q_points, q_tets, t_q = tetgen("pq1.2", stl, folder)
        runs["reconnect"].append(t_r)
        runs["remove"].append(t_m)
        runs["tetgen"].append(t_q)
    t_r, t_m, t_q = (statistics.median(runs[k]) for k in ("reconnect", "remove", "tetgen"))
    ours_runs = [r + m for r, m in zip(runs["reconnect"], runs["remove"])]
    ours = benchlib.quality_counts(out)
    peer = benchlib.quality_counts(meshes.to_unstructured_grid(q_points, q_tets))
    rows = [("raw tetrahedralisation (`tetgen -pY`)", before, t_raw),
            ("ours: Reconnect + Remove", ours, statistics.median(ours_runs)),
            ("TetGen anew (`tetgen -pq1.2`)", peer, t_q)]
    lines = ["# A raw tetrahedralisation of a CAD surface: repaired, or meshed anew", "",
             "Command: `pvpython bench/bench_slivers.py --plugin ... --output %s` (%s UTC, vtkSMPTools backend %s, "
             "%d cores)" % (args.output, datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"),
                           vtkSMPTools.GetBackend(), os.cpu_count()), "",
             "| mesh | tets | interior nodes | Type I-IV | with an interior node | inverted or flat | min dihedral | seconds |",
             "|---|---|---|---|---|---|---|---|"]
    for name, m, seconds in rows:
        lines.append("| %s | %d | %d | %d | %d | %d | %.2f | %.2f |" % (
            name, m["tets"], m["interior_nodes"], m["typed"], m["typed_interior"], m["inverted"], m["min_dihedral"],
            seconds))
    lines += ["", "Seconds: medians of %d runs of each, taken in turn (ours %.2f-%.2f s, TetGen %.2f-%.2f s). "
              "Ours: Reconnect %.2f s + Remove Degenerate Tets %.2f s; both %.2fx TetGen's time; TetGen: wall time of "
              "its process (reading the surface and writing the mesh included). A degenerate tet with no interior "
              "node has every node locked on the boundary: it can only be reconnected or split." % (
                  len(ours_runs), min(ours_runs), max(ours_runs), min(runs["tetgen"]), max(runs["tetgen"]),
                  t_r, t_m, statistics.median(ours_runs) / t_q)]
    benchlib.write_report(args.output, "bench_slivers.md", lines)


if __name__ == "__main__":
    main()
