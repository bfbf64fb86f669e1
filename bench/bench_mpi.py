"""Benchmark: the stages in ParaView's distributed engine. The sheared cube
(z' = z + 1.5y) is cut in two at x = 1/2 and written as a two-piece .pvtu;
`mpiexec -np 2 pvbatch` runs Reconnect + Remove Degenerate Tets on it, one
piece per rank, with the seams' second phase (SeamRings 1-3; 2 is the default)
and without it (0: the faces of the cut stay); beside them the serial run on the
whole mesh. In one run: seconds (from the read to the last stage's end, on the
slowest rank), and, on the pieces merged, the degenerate tets left (typed I-IV,
with an interior node) and the minimum dihedral angle by Compute EE/NE Quality.
Every run uses the Sequential SMP backend (two ranks already fill two cores).

    pvpython bench/bench_mpi.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/bench
"""
import datetime
import json
import os
import subprocess

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402
from paraview import servermanager, simple  # noqa: E402

# What every rank runs: its piece through both stages; rank 0 writes the figures.
RANK_SCRIPT = """
import json, os, sys, time
from paraview import simple
from vtkmodules.vtkParallelCore import vtkMultiProcessController
folder, rings = sys.argv[1], int(sys.argv[2])
simple.LoadPlugin(os.environ["LOCALREMESH_PLUGIN"], remote=False, ns=vars(simple))
controller = vtkMultiProcessController.GetGlobalController()
controller.Barrier()
start = time.perf_counter()
reader = simple.XMLPartitionedUnstructuredGridReader(FileName=[os.path.join(folder, "cube.pvtu")])
reconnected = simple.ReconnectDPFlips(Input=reader, SeamRings=rings)
removed = simple.RemoveDegenerateTets(Input=reconnected, SeamRings=rings)
removed.UpdatePipeline()
controller.Barrier()
seconds = time.perf_counter() - start
def tuple_of(proxy, name):
    array = proxy.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray(name)
    return [array.GetComponent(0, k) for k in range(array.GetNumberOfComponents())] if array else None
if controller.GetLocalProcessId() == 0:
    with open(os.path.join(folder, "figures-%d.json" % rings), "w") as f:
        json.dump({"seconds": seconds, "reconnect_seams": tuple_of(reconnected, "PieceSeams"),
                   "remove_seams": tuple_of(removed, "PieceSeams")}, f)
simple.SaveData(os.path.join(folder, "out-%d.pvtu" % rings), proxy=removed, DataMode="Binary")
"""


def run_ranks(folder, plugin, rings, ranks):
    script = os.path.join(folder, "rank_script.py")
    with open(script, "w") as f:
        f.write(RANK_SCRIPT)
    # pvpython is itself a singleton MPI process: its OpenMPI variables would
    # confuse the mpiexec started from it
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", LOCALREMESH_PLUGIN=plugin)
    subprocess.run(["mpiexec", "--oversubscribe", "-np", str(ranks), "pvbatch", "--symmetric", script, folder,
                    str(rings)], check=True, capture_output=True, env=env)
    with open(os.path.join(folder, "figures-%d.json" % rings)) as f:
        figures = json.load(f)
    pieces = simple.XMLPartitionedUnstructuredGridReader(FileName=[os.path.join(folder, "out-%d.pvtu" % rings)])
    merged = simple.CleantoGrid(Input=pieces)
    figures.update(benchlib.quality_counts(servermanager.Fetch(merged)))
    simple.Delete(merged)
    simple.Delete(pieces)
    return figures


def main():
    parser = benchlib.arguments(__doc__, size=(0.03, "gmsh size of the cube (0.03: ~180k tets)"))
    parser.add_argument("--deformation", default="shear", choices=["shear", "compress", "stretch"])
    parser.add_argument("--rings", type=int, nargs="+", default=[0, 1, 2, 3], help="SeamRings values to run")
    args, folder = benchlib.start(parser, "mpi")
    folder = os.path.abspath(folder)
    points, tets = meshes.cube_mesh(args.size, args.deformation, folder)
    meshes.write_pieces(folder, points, tets)
    grid = meshes.to_unstructured_grid(points, tets)
    before = benchlib.quality_counts(grid)
    reconnected, t_r = benchlib.timed(simple.ReconnectDPFlips, grid)
    removed, t_m = benchlib.timed(simple.RemoveDegenerateTets, reconnected)
    rows = [("the input", before, None, None), ("serial, whole mesh", benchlib.quality_counts(removed), t_r + t_m, None)]
    for rings in args.rings:
        f = run_ranks(folder, args.plugin, rings, 2)
        rows.append(("2 ranks, SeamRings %d" % rings, f, f["seconds"], f["remove_seams"]))
    lines = ["# The stages under MPI: a two-piece .pvtu, with and without the seams' second phase", "",
             "Command: `pvpython bench/bench_mpi.py --plugin ... --output %s --size %g --deformation %s` (%s UTC, Sequential "
             "backend, %d cores); the %s cube, %d tets, cut at x = 1/2." % (
                 args.output, args.size, args.deformation, datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), os.cpu_count(),
                 {"shear": "sheared", "compress": "compressed", "stretch": "stretched"}[args.deformation], len(tets)), "",
             "| run | tets | Type I-IV | with an interior node | inverted or flat | min dihedral | seconds "
             "| Remove's layer (cut faces, cells) |",
             "|---|---|---|---|---|---|---|---|"]
    for name, m, seconds, seams in rows:
        lines.append("| %s | %d | %d | %d | %d | %.2f | %s | %s |" % (
            name, m["tets"], m["typed"], m["typed_interior"], m["inverted"], m["min_dihedral"],
            "" if seconds is None else "%.2f" % seconds, "" if not seams else "%d, %d" % (seams[1], seams[2])))
    lines += ["", "Seconds: the serial run's two filter updates; the ranks' from the read of the pieces to the end of "
              "Remove Degenerate Tets (pvbatch's start and the write not counted). Both stages run the second "
              "phase; the layer column is Remove's."]
    benchlib.write_report(args.output, "bench_mpi.md", lines)


if __name__ == "__main__":
    main()
