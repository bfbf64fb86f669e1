"""What the benchmarks do the same way: the start of their command line, peak
memory of a filter in this process, wall time and peak memory of a peer's
process, the peers (mmg3d, TetGen), and the report.

Importing it also makes the rest importable, for every bench script (they run
from any folder, as `pvpython bench/bench_X.py` or `python3 bench/bench_X.py`):
the helper package tools/localremesh_tools (meshes, pvpython helpers), the
examples whose loops two benchmarks time (Examples/sphere_duct.py,
Examples/oscillating.py), and the package localremesh of the build
(build/python; an installed one first).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
sys.path.insert(1, os.path.join(ROOT, "Examples"))
sys.path.append(os.path.join(ROOT, "build", "python"))  # (an installed package first)

from localremesh_tools import meshes, pipeline  # noqa: E402


def arguments(doc, plugin=True, size=None, backend=None):
    """The start of a benchmark's command line: --plugin SO (required; plugin=False for
    the benchmarks without ParaView), --output (default bench-output), --size X (size:
    (default, help)), --backend NAME (the vtkSMPTools backend, default STDThread;
    backend: its help text)."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    if plugin:
        parser.add_argument("--plugin", required=True, help="the LocalRemesh plugin (LocalRemesh.so)")
    parser.add_argument("--output", default="bench-output", help="folder for the report, caches and meshes")
    if size:
        parser.add_argument("--size", type=float, default=size[0], help=size[1])
    if backend:
        parser.add_argument("--backend", default="STDThread", help=backend)
    return parser


def start(parser, subfolder=None, load_plugin=True, set_backend=True):
    """Parses the command line and makes --output (and output/subfolder); loads --plugin
    into paraview.simple and sets the --backend of vtkSMPTools (each when the parser has
    it and not told otherwise: a loop of Examples/ loads the plugin itself). Returns
    (args, the folder made)."""
    args = parser.parse_args()
    folder = os.path.join(args.output, subfolder) if subfolder else args.output
    os.makedirs(folder, exist_ok=True)
    if load_plugin and getattr(args, "plugin", None):
        pipeline.load_plugin(args.plugin)
    if set_backend and getattr(args, "backend", None):
        from vtkmodules.vtkCommonCore import vtkSMPTools
        vtkSMPTools.SetBackend(args.backend)
    return args, folder


def status_kib(field):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    raise RuntimeError(field)


def peak_extra_mib(run):
    """Runs run() and returns the rise of this process's peak RSS (VmHWM, reset
    through /proc/self/clear_refs) over its resident size before, in MiB, and
    that resident size."""
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")  # resets VmHWM to the current RSS
    before = status_kib("VmRSS")
    run()
    return {"extra_mib": (status_kib("VmHWM") - before) / 1024.0, "resident_mib": before / 1024.0}


# Runs a command and reports its wall time and peak RSS (of the command alone:
# a fresh python process waits for it, so RUSAGE_CHILDREN holds just that one).
_MEASURE = """
import json, resource, subprocess, sys, time
start = time.perf_counter()
done = subprocess.run(sys.argv[1:], capture_output=True, text=True)
seconds = time.perf_counter() - start
print(json.dumps({"seconds": seconds, "peak_mib": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0,
                  "returncode": done.returncode, "stdout": done.stdout, "stderr": done.stderr}))
"""


def run_measured(command):
    """(seconds, peak MiB, stdout) of a peer's process; raises when it fails."""
    out = subprocess.run(["python3", "-c", _MEASURE] + command,
                         capture_output=True, text=True, check=True).stdout
    result = json.loads(out.strip().splitlines()[-1])
    if result["returncode"] != 0:
        error = RuntimeError("%s failed (exit status %d): %s" % (command[0], result["returncode"], result["stderr"][-2000:]))
        error.returncode = result["returncode"]
        raise error
    return result["seconds"], result["peak_mib"], result["stdout"]


def tetgen_on_boundary(points, tets, folder, name):
    """TetGen -pq1.2 (a peer meshing anew) on the boundary triangles of a tet
    mesh: (points, tets, seconds of its process)."""
    faces = meshes.boundary_faces(tets)
    used = np.unique(faces)
    index = -np.ones(len(points), dtype=np.int64)
    index[used] = np.arange(len(used))
    base = os.path.join(folder, name)
    with open(base + ".smesh", "w") as f:
        f.write("%d 3 0 0\n" % len(used))
        for i, v in enumerate(used):
            f.write("%d %.17g %.17g %.17g\n" % (i, *points[v]))
        f.write("%d 0\n" % len(faces))
        for a, b, c in index[faces]:
            f.write("3 %d %d %d\n" % (a, b, c))
        f.write("0\n0\n")
    start = time.perf_counter()
    subprocess.run(["tetgen", "-pq1.2zQ", base + ".smesh"], check=True, capture_output=True)
    seconds = time.perf_counter() - start
    p, t = meshes.read_tetgen(base + ".1")
    return p, t, seconds


def write_report(folder, name, lines):
    """Writes lines as folder/name (markdown) and prints them."""
    text = "\n".join(lines) + "\n"
    with open(os.path.join(folder, name), "w") as f:
        f.write(text)
    print(text)


def timed(make, grid, **properties):
    """(a copy of the output, wall seconds of the filter's update) of
    make(a producer of grid, **properties), e.g. make = simple.ReconnectDPFlips."""
    from paraview import servermanager, simple
    source = pipeline.producer(grid)
    proxy = make(source, **properties)
    start = time.perf_counter()
    proxy.UpdatePipeline()
    seconds = time.perf_counter() - start
    out = servermanager.Fetch(proxy)
    simple.Delete(proxy)
    simple.Delete(source)
    return out, seconds


def quality_counts(grid):
    """Counts of a grid by Compute EE/NE Quality: tets, typed I-IV, those with a
    free (interior) node, inverted or flat, min dihedral."""
    from paraview import simple
    src = pipeline.producer(grid)
    q = simple.ComputeEENEQuality(Input=src)
    data = pipeline.fetch(q)
    types = pipeline.cell_array(data, "DegenerateType")
    tets = pipeline.tets_of(data)
    boundary = meshes.boundary_node_mask(tets, data.GetNumberOfPoints())
    interior = ~np.all(boundary[tets], axis=1)
    typed = (types >= 1) & (types <= 4)
    result = dict(tets=int(len(tets)), typed=int(np.count_nonzero(typed)),
                  typed_interior=int(np.count_nonzero(typed & interior)),
                  inverted=int(np.count_nonzero(types == 5)), interior_nodes=int(np.count_nonzero(~boundary)),
                  min_dihedral=float(pipeline.cell_array(data, "MinDihedralAngle").min()))
    simple.Delete(q)
    simple.Delete(src)
    return result


def find_mmg():
    candidates = [os.environ.get("MMG3D", ""), shutil.which("mmg3d_O3") or "",
                  os.path.join(ROOT, "build", "peers", "mmg3d", "mmg3d_O3")]
    return next((c for c in candidates if c and os.access(c, os.X_OK)), None)


def run_mmg(mmg, points, tets, work, options=("-nomove", "-noinsert"), timeout=None):
    """mmg3d -optim on the mesh (its boundary triangles Required): (points, tets,
    seconds, peak MiB) of its process; with `timeout` (seconds) a TimeoutError when
    it runs longer (mmg3d can cycle forever on a deformed mesh)."""
    faces = meshes.boundary_faces(tets) + 1
    path_in, path_out = os.path.join(work, "mmg_in.mesh"), os.path.join(work, "mmg_out.mesh")
    with open(path_in, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(points))
        np.savetxt(f, np.column_stack([points, np.zeros(len(points))]), fmt="%.17g %.17g %.17g %d")
        f.write("Tetrahedra\n%d\n" % len(tets))
        np.savetxt(f, np.column_stack([tets + 1, np.zeros(len(tets), dtype=np.int64)]), fmt="%d")
        f.write("Triangles\n%d\n" % len(faces))
        np.savetxt(f, np.column_stack([faces, np.arange(1, len(faces) + 1)]), fmt="%d")
        f.write("RequiredTriangles\n%d\n" % len(faces))
        np.savetxt(f, np.arange(1, len(faces) + 1), fmt="%d")
        f.write("End\n")
    command = [mmg, "-in", path_in, "-out", path_out, "-optim"] + list(options) + ["-nosurf", "-nofem", "-v", "0"]
    try:
        seconds, peak, _ = run_measured((["timeout", "%g" % timeout] if timeout else []) + command)
    except RuntimeError as error:
        if timeout and getattr(error, "returncode", None) == 124:  # (timeout(1)'s status when it stopped mmg)
            raise TimeoutError("%s did not finish in %g s" % (os.path.basename(mmg), timeout)) from error
        raise
    with open(path_out) as f:
        words = f.read().split()
    def section(name, width):
        i = words.index(name)
        n = int(words[i + 1])
        return np.array(words[i + 2:i + 2 + n * width], dtype=float).reshape(n, width)
    out_points = section("Vertices", 4)[:, :3]
    out_tets = section("Tetrahedra", 5)[:, :4].astype(np.int64) - 1
    return out_points, out_tets, seconds, peak
