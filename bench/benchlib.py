"""What the benchmarks do the same way: peak memory of a filter in this
process, wall time and peak memory of a peer's process, and the report."""
import json
import os
import shutil
import subprocess
import time

import numpy as np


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
    source = simple.TrivialProducer()
    source.GetClientSideObject().SetOutput(grid)
    source.UpdatePipeline()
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
    import numpy as np
    from paraview import servermanager, simple
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import meshes
    src = simple.TrivialProducer()
    src.GetClientSideObject().SetOutput(grid)
    q = simple.ComputeEENEQuality(Input=src)
    data = servermanager.Fetch(q)
    types = vtk_to_numpy(data.GetCellData().GetArray("DegenerateType"))
    tets = vtk_to_numpy(data.GetCells().GetConnectivityArray()).reshape(-1, 4)
    boundary = meshes.boundary_node_mask(tets, data.GetNumberOfPoints())
    interior = ~np.all(boundary[tets], axis=1)
    typed = (types >= 1) & (types <= 4)
    result = dict(tets=int(len(tets)), typed=int(np.count_nonzero(typed)),
                  typed_interior=int(np.count_nonzero(typed & interior)),
                  inverted=int(np.count_nonzero(types == 5)), interior_nodes=int(np.count_nonzero(~boundary)),
                  min_dihedral=float(vtk_to_numpy(data.GetCellData().GetArray("MinDihedralAngle")).min()))
    simple.Delete(q)
    simple.Delete(src)
    return result


FACES = [(1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)]


def boundary_faces(tets):
    faces = np.sort(tets[:, FACES].reshape(-1, 3), axis=1)
    unique, counts = np.unique(faces, axis=0, return_counts=True)
    return unique[counts == 1]


def find_mmg():
    candidates = [os.environ.get("MMG3D", ""), shutil.which("mmg3d_O3") or "",
                  os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "peers", "mmg3d", "mmg3d_O3")]
    return next((c for c in candidates if c and os.access(c, os.X_OK)), None)


def run_mmg(mmg, points, tets, work, options=("-nomove", "-noinsert"), timeout=None):
    """mmg3d -optim on the mesh (its boundary triangles Required): (points, tets,
    seconds, peak MiB) of its process; with `timeout` (seconds) a TimeoutError when
    it runs longer (mmg3d can cycle forever on a deformed mesh)."""
    faces = boundary_faces(tets) + 1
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
