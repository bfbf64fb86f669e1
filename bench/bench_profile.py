"""Benchmark: where each stage's time goes at ~1M tets. Every stage runs on the
sheared gmsh cube of the steady-state benchmark (Remove Degenerate Tets on the
reconnected cube, as in a pipeline) in a pvpython process of its own under
`perf record`; the samples are sorted by function into what the stage spends
them on (conversion in and out, adjacency, locks and the OpenMesh surface,
quality and classification, the sweep, the repairs, size control, copies and
allocation), beside the process's own start-up and the reading of its input,
which are not the stage's. Needs `perf` (Debian `linux-perf`); without it the
benchmark says so and writes nothing. PROFILE_OTHERS=1 lists the functions
counted as "other" (for extending the patterns).

    pvpython bench/bench_profile.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/bench
"""
import collections
import datetime
import os
import re
import shutil
import subprocess

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402

# What each process runs: read the input, run one stage, print its seconds.
STAGE_SCRIPT = """
import sys, time
from paraview import simple
from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
simple.LoadPlugin(sys.argv[1], remote=False, ns=vars(simple))
vtkSMPTools.SetBackend(sys.argv[4])
reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(sys.argv[2])
reader.Update()
source = simple.TrivialProducer()
source.GetClientSideObject().SetOutput(reader.GetOutput())
source.UpdatePipeline()
stage = getattr(simple, sys.argv[3])(Input=source)
start = time.perf_counter()
stage.UpdatePipeline()
print("SECONDS %.3f" % (time.perf_counter() - start))
"""

# Function name patterns, first match wins: what a sample is spent on.
CATEGORIES = [
    ("start-up (ParaView, Python)", r"do_lookup|_dl_|strcmp|strlen|Py|ld-linux|libpython|libvtkRemoting|jsoncpp|"
                                    r"dynamic_cast|GetClassName|libvtkPVVTKExtensions|basic_string|cxa_finalize"),
    ("reading the input", r"vtkXML|Base64|inflate|adler32|libz|ParseBuffer|istream|libexpat|libvtkIOCore|filebuf"),
    ("adjacency", r"BuildAdjacency|FaceEntry"),
    ("conversion in", r"ToTetMesh|CopyPoints|CheckConnectivity|ReadSweepMemory"),
    ("conversion out and arrays", r"WriteCells|WriteEditedMesh|ReplayPointData|WriteUnchangedMesh|WriteSweepMemory|"
                                  r"vtkDataSetAttributes|CopyData|InterpolateTuple|vtkAOSDataArrayTemplate|vtkCellArray|"
                                  r"vtkUnstructuredGrid|vtkFieldData"),
    ("locks and the OpenMesh surface", r"LockedSurface|OpenMesh|ComputeLocks|LockedFaceSet|MeshLocks"),
    ("size control", r"EdgeSizing|AdaptSize|FindOutOfBand|TargetSize|MeshSizes|SizeMemory|CountOutOfBand"),
    ("the repairs", r"NodePlacement|BestPosition|StarFunction|RepairTet|SplitPlans|RelocationPlans|LocalCopy|Cavity|"
                    r"EvaluateRepair|PlaceCentre|ApplyRepair|DegenerateRepair|Remover|RepairWithReconnection|PointSource"),
    ("the sweep", r"EdgeRemoval|FaceRemoval|GetEdgeRing|Reconnect|ReplaceTets|NeighbourhoodKeys|SweepMemory|"
                  r"NothingToGain|ContainingTet|Centroid|VertexStar|SubMesh"),
    ("quality and classification", r"TetObjective|ClassifyTet|Classify|ComputeTetQuality|Dihedral|atan2|acos|sqrt|"
                                   r"GetTetPoints|MinimumObjective|"
                                   r"Orient3D|ShapeFactor|Distance|Summari[sz]e|TetScoreCache|TetGeometry|EquiangleSkew|"
                                   r"Predicates|CGAL|Interval"),
    ("copies and allocation", r"memmove|memcpy|memset|memcmp|malloc|free|operator new|operator delete|_int_|realloc|"
                              r"unlink_chunk"),
    ("sorting and searching in the core", r"LocalRemesh\.so .*std::(__introsort|__insertion_sort|__find_if|sort|"
                                          r"__adjust_heap|__unguarded)"),
]
KERNEL = "kernel (page faults, threads)"


def categorise(report):
    """{category: percent} from `perf report --no-children --sort dso,symbol` text."""
    shares = collections.Counter()
    for line in report.splitlines():
        m = re.match(r"\s*([\d.]+)%\s+(\S+)\s+\[(.)\]\s+(.*)$", line)
        if not m:
            continue
        percent, dso, kind, symbol = float(m.group(1)), m.group(2), m.group(3), m.group(4)
        if kind == "k":
            shares[KERNEL] += percent
            continue
        text = dso + " " + symbol
        for name, pattern in CATEGORIES:
            if re.search(pattern, text):
                shares[name] += percent
                break
        else:
            shares["other"] += percent
            if os.environ.get("PROFILE_OTHERS"):
                print("other: %.2f%% %s" % (percent, text[:150]))
    return shares


def profile(plugin, mesh_path, stage, backend, folder):
    script = os.path.join(folder, "stage.py")
    with open(script, "w") as f:
        f.write(STAGE_SCRIPT)
    data = os.path.join(folder, "%s-%s.perf" % (stage, backend))
    run = subprocess.run(["perf", "record", "-F", "999", "-o", data, "pvpython", script, plugin, mesh_path, stage,
                          backend], capture_output=True, text=True, check=True)
    seconds = float(re.search(r"SECONDS ([\d.]+)", run.stdout).group(1))
    report = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "dso,symbol", "--stdio"],
                            capture_output=True, text=True, check=True).stdout
    os.remove(data)
    return seconds, categorise(report)


def main():
    parser = benchlib.arguments(__doc__, size=(0.0165, "gmsh edge of the sheared cube (0.0165: ~1M tets)"),
                                backend="vtkSMPTools backend of each stage's process")
    if not shutil.which("perf"):
        parser.parse_args()
        print("bench_profile: perf is not installed (Debian linux-perf); nothing measured")
        return
    args, folder = benchlib.start(parser, "profile", set_backend=False)  # (each stage's process sets it)
    folder = os.path.abspath(folder)
    from paraview import simple
    points, tets = meshes.cube_mesh(args.size, "shear", os.path.join(args.output, "cache"))
    deformed = os.path.join(folder, "deformed.vtu")
    meshes.write_vtu(meshes.to_unstructured_grid(points, tets), deformed)
    reconnected = os.path.join(folder, "reconnected.vtu")
    out, _ = benchlib.timed(simple.ReconnectDPFlips, meshes.to_unstructured_grid(points, tets))
    meshes.write_vtu(out, reconnected)
    runs = [("ComputeEENEQuality", deformed), ("ReconnectDPFlips", deformed), ("RemoveDegenerateTets", reconnected),
            ("LocalRemesh", deformed)]
    results = [(stage, path) + profile(args.plugin, path, stage, args.backend, folder) for stage, path in runs]
    names = [KERNEL] + [n for n, _ in CATEGORIES] + ["other"]
    lines = ["# Where each stage's time goes at ~1M tets", "",
             "Command: `pvpython bench/bench_profile.py --plugin ... --output %s --size %g` (%s UTC, vtkSMPTools backend "
             "%s, %d cores); the sheared gmsh cube, %d tets; Remove Degenerate Tets on the reconnected cube. Each stage "
             "in its own pvpython process under `perf record -F 999`; percent of the process's samples, by function."
             % (args.output, args.size, datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), args.backend,
                os.cpu_count(), len(tets)), "",
             "| spent on | " + " | ".join(stage for stage, *_ in results) + " |",
             "|---|" + "---|" * len(results),
             "| the stage's update, seconds | " + " | ".join("%.2f" % r[2] for r in results) + " |"]
    for name in names:
        if any(r[3][name] >= 0.05 for r in results):
            lines.append("| %s | " % name + " | ".join("%.1f%%" % r[3][name] for r in results) + " |")
    lines += ["", "The start-up and the reading of the input are the process's, not the stage's; the rest is the "
              "stage's own, sorted by function name (`bench/bench_profile.py` lists the patterns)."]
    benchlib.write_report(args.output, "bench_profile.md", lines)


if __name__ == "__main__":
    main()
