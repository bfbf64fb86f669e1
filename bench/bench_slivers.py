"""Benchmark: raw tetrahedralisations of CAD surfaces. The surface of each part
(Examples/Data/cad_part.geo, and an L bracket, an open thin-walled box, a knife
of 9.46 degrees (a 2-long edge) and a flange with bolt holes from gmsh's OpenCASCADE kernel, all
meshed coarsely and by curvature as a CAD export would be: long thin triangles)
is tetrahedralised as it is (`tetgen -pY`: no node added, so every node is on
the boundary and locked, and most bad tets can only be reconnected), then
Reconnect + Remove Degenerate Tets repair it; beside them TetGen meshes the same
surface anew with quality bounds (`tetgen -pq1.2`, the alternative a user has).
In one run: seconds, and the tets left degenerate (typed I-IV, with an interior
node, inverted) by Compute EE/NE Quality.

    pvpython bench/bench_slivers.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/bench
"""
import datetime
import os
import statistics
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.vtkCommonCore import vtkSMPTools  # noqa: E402

GEO = os.path.join(HERE, "..", "Examples", "Data", "cad_part.geo")
# cad_part.geo's sizing: coarse, by curvature, the triangles long and thin
SIZING = ("Mesh.MeshSizeMin = 0.01;\nMesh.MeshSizeMax = 2;\nMesh.MeshSizeFromCurvature = 16;\n"
          "Mesh.MeshSizeExtendFromBoundary = 0;\nMesh.Algorithm = 1;\n")
PARTS = {
    "bracket": "Box(1) = {0, 0, 0, 2, 1, 0.1};\nBox(2) = {0, 0, 0, 0.1, 1, 1.2};\n"
               "BooleanUnion(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};\n"
               "Cylinder(4) = {1.2, 0.5, -0.1, 0, 0, 0.3, 0.2};\n"
               "BooleanDifference(5) = {Volume{3}; Delete;}{Volume{4}; Delete;};\n",
    "thin_box": "Box(1) = {0, 0, 0, 2, 1, 0.8};\nBox(2) = {0.05, 0.05, 0.05, 1.9, 0.9, 0.8};\n"
                "BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};\n",
    "knife": "Wedge(1) = {0, 0, 0, 0.6, 0.1, 2, 0};\nCylinder(2) = {0.15, -0.1, 1, 0, 0.3, 0, 0.03};\n"
             "BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};\n",
    "flange": "Cylinder(1) = {0, 0, 0, 0, 0, 0.1, 1};\nCylinder(2) = {0, 0, 0, 0, 0, 0.8, 0.4};\n"
              "BooleanUnion(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};\n"
              "Cylinder(4) = {0, 0, -0.1, 0, 0, 1, 0.3};\n"
              "Cylinder(5) = {0.7, 0, -0.1, 0, 0, 0.3, 0.08};\nCylinder(6) = {-0.7, 0, -0.1, 0, 0, 0.3, 0.08};\n"
              "Cylinder(7) = {0, 0.7, -0.1, 0, 0, 0.3, 0.08};\nCylinder(8) = {0, -0.7, -0.1, 0, 0, 0.3, 0.08};\n"
              "BooleanDifference(9) = {Volume{3}; Delete;}{Volume{4:8}; Delete;};\n",
}


def surface_stl(folder, part):
    """The part's surface as gmsh meshes it (cad_part from its file, the others from PARTS)."""
    stl = os.path.join(folder, part + ".stl")
    geo = GEO
    if part != "cad_part":
        geo = os.path.join(folder, part + ".geo")
        with open(geo, "w") as f:
            f.write('SetFactory("OpenCASCADE");\n' + PARTS[part] + SIZING)
    subprocess.run(["gmsh", "-2", geo, "-format", "stl", "-o", stl], check=True, capture_output=True)
    return stl


def tetgen(switches, stl, folder):
    """(points, tets, seconds) of `tetgen -<switches>Q` on the surface, in its own folder."""
    work = os.path.join(folder, "tetgen_%s_%s" % (os.path.basename(stl)[:-4], switches.replace(".", "_")))
    os.makedirs(work, exist_ok=True)
    copy = os.path.join(work, "part.stl")
    with open(stl, "rb") as src, open(copy, "wb") as dst:
        dst.write(src.read())
    seconds, _, _ = benchlib.run_measured(["tetgen", "-" + switches + "Q", copy])
    points, tets = meshes.read_tetgen(os.path.join(work, "part.1"))
    return points, tets, seconds


def main():
    parser = benchlib.arguments(__doc__, backend="vtkSMPTools backend")
    parser.add_argument("--parts", default="cad_part," + ",".join(PARTS), help="of cad_part, " + ", ".join(PARTS))
    parser.add_argument("--repeat", type=int, default=3,
                        help="runs of each, taken in turn (the seconds reported are the medians)")
    parser.add_argument("--flip-planar-boundary", action="store_true",
                        help="Remove Degenerate Tets with Flip Planar Boundary (off by default)")
    args, folder = benchlib.start(parser, "slivers")
    lines = ["# Raw tetrahedralisations of CAD surfaces: repaired, or meshed anew", "",
             "Command: `pvpython bench/bench_slivers.py --plugin ... --output %s%s` (%s UTC, vtkSMPTools backend %s, "
             "%d cores)" % (args.output, " --flip-planar-boundary" if args.flip_planar_boundary else "", datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"),
                           vtkSMPTools.GetBackend(), os.cpu_count()), "",
             "| part | mesh | tets | interior nodes | Type I-IV | with an interior node | inverted or flat "
             "| min dihedral | seconds |",
             "|---|---|---|---|---|---|---|---|---|"]
    notes = []
    for part in args.parts.split(","):
        stl = surface_stl(folder, part)
        points, tets, t_raw = tetgen("pY", stl, folder)
        raw = meshes.to_unstructured_grid(points, tets)
        before = benchlib.quality_counts(raw)
        # Both, in turn, several times: on a shared machine one run of either can
        # take half again as long as the next (the results are the same each time).
        runs = {"reconnect": [], "remove": [], "tetgen": []}
        for _ in range(max(1, args.repeat)):
            reconnected, t_r = benchlib.timed(simple.ReconnectDPFlips, raw)
            out, t_m = benchlib.timed(simple.RemoveDegenerateTets, reconnected,
                                      FlipPlanarBoundary=int(args.flip_planar_boundary))
            q_points, q_tets, t_q = tetgen("pq1.2", stl, folder)
            runs["reconnect"].append(t_r)
            runs["remove"].append(t_m)
            runs["tetgen"].append(t_q)
        t_r, t_m, t_q = (statistics.median(runs[k]) for k in ("reconnect", "remove", "tetgen"))
        ours_runs = [r + m for r, m in zip(runs["reconnect"], runs["remove"])]
        ours = benchlib.quality_counts(out)
        peer = benchlib.quality_counts(meshes.to_unstructured_grid(q_points, q_tets))
        bounded = sum(out.GetFieldData().GetArray("LeftBoundedBySurface").GetTuple(0))
        rows = [("raw tetrahedralisation (`tetgen -pY`)", before, t_raw),
                ("ours: Reconnect + Remove", ours, statistics.median(ours_runs)),
                ("TetGen anew (`tetgen -pq1.2`)", peer, t_q)]
        for name, m, seconds in rows:
            lines.append("| %s | %s | %d | %d | %d | %d | %d | %.2f | %.2f |" % (
                part, name, m["tets"], m["interior_nodes"], m["typed"], m["typed_interior"], m["inverted"],
                m["min_dihedral"], seconds))
        notes.append("%s: ours %.2f-%.2f s (Reconnect %.2f + Remove %.2f), TetGen %.2f-%.2f s, ours / TetGen %.2f; "
                     "%d left bounded by the locked surface" % (
                         part, min(ours_runs), max(ours_runs), t_r, t_m, min(runs["tetgen"]), max(runs["tetgen"]),
                         statistics.median(ours_runs) / t_q, bounded))
    lines += ["", "Seconds: medians of %d runs of each, taken in turn; TetGen: wall time of its process (reading "
              "the surface and writing the mesh included). A degenerate tet with no interior node has every node "
              "locked on the boundary: it can only be reconnected or split." % max(1, args.repeat), ""]
    lines += ["- " + n for n in notes]
    benchlib.write_report(args.output, "bench_slivers.md", lines)


if __name__ == "__main__":
    main()
