"""Benchmark: Compute EE/NE Quality (all 11 measures + classification) against
ParaView's own Mesh Quality computing one tet measure, same input, same
pvpython process, for each vtkSMPTools backend. Peak memory of each filter is
measured in a fresh child process (so that no filter reuses memory another
freed): the rise of its peak RSS (VmHWM, reset through /proc/self/clear_refs
once the mesh is loaded) over its resident size before the run, output included.

    pvpython bench/bench_quality.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so
"""
import argparse
import json
import os
import subprocess
import time

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.vtkCommonCore import vtkSMPTools  # noqa: E402

PEERS = {
    "ours": lambda src: simple.ComputeEENEQuality(Input=src),
    "MeshQuality(RadiusRatio)": lambda src: simple.MeshQuality(Input=src, TetQualityMeasure="Radius Ratio"),
    "MeshQuality(Shape)": lambda src: simple.MeshQuality(Input=src, TetQualityMeasure="Shape"),
}


def source_for(args):
    points, tets = meshes.cube_mesh(args.size, args.deform, args.output)
    src = benchlib.pipeline.producer(meshes.to_unstructured_grid(points, tets))
    return src, len(points), len(tets)


def seconds_once(make, src):
    proxy = make(src)
    start = time.perf_counter()
    proxy.UpdatePipeline()
    seconds = time.perf_counter() - start
    simple.Delete(proxy)
    return seconds


def peak_extra_mib(args):
    """In a child process: one filter's peak RSS above the loaded mesh."""
    src, _, _ = source_for(args)
    print(json.dumps(benchlib.peak_extra_mib(lambda: PEERS[args.child](src).UpdatePipeline())))


def main():
    parser = benchlib.arguments(__doc__, size=(0.0165, "gmsh edge length (0.0165: ~1M tets)"))
    parser.add_argument("--deform", default="compress")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args, _ = benchlib.start(parser)
    if args.child:
        return peak_extra_mib(args)
    src, npoints, ntets = source_for(args)
    results = {"points": npoints, "tets": ntets, "deformation": args.deform,
               "seconds": {}, "memory_mib": {}}
    for backend in ["Sequential", "STDThread"]:
        vtkSMPTools.SetBackend(backend)
        # chosen, so that our filters keep it (they take every core on the Sequential default)
        os.environ["VTK_SMP_BACKEND_IN_USE"] = backend
        # rounds interleave the filters, so that a noisy neighbour on the
        # machine slows all of them alike; the best round of each is kept
        times = {name: [] for name in PEERS}
        for _ in range(args.repeat):
            for name, make in PEERS.items():
                times[name].append(seconds_once(make, src))
        for name in PEERS:
            results["seconds"]["%s/%s" % (name, backend)] = min(times[name])
    for name in PEERS:
        out = subprocess.run(["pvpython", os.path.abspath(__file__), "--plugin", args.plugin,
                              "--output", args.output, "--size", str(args.size),
                              "--deform", args.deform, "--child", name],
                             capture_output=True, text=True, check=True,
                             # fixed mmap threshold: big arrays get fresh pages, not
                             # memory that loading the mesh freed
                             env=dict(os.environ, MALLOC_MMAP_THRESHOLD_="65536")).stdout
        results["memory_mib"][name] = json.loads(out.strip().splitlines()[-1])

    s = results["seconds"]
    lines = ["# Compute EE/NE Quality vs Mesh Quality: %d tets, %d points (gmsh cube, %s)" %
             (ntets, npoints, args.deform),
             "", "| filter | backend | seconds | ours / this | peak extra MiB |", "|---|---|---|---|---|"]
    for backend in ["Sequential", "STDThread"]:
        ours = s["ours/" + backend]
        for name in PEERS:
            t = s["%s/%s" % (name, backend)]
            lines.append("| %s | %s | %.3f | %.2f | %.0f |" % (
                name, backend, t, ours / t, results["memory_mib"][name]["extra_mib"]))
    lines += ["", "resident with the mesh loaded: %.0f MiB; cores: %d; best of %d runs;"
              " peak memory measured with the default (Sequential) backend" %
              (results["memory_mib"]["ours"]["resident_mib"], os.cpu_count(), args.repeat)]
    text = "\n".join(lines) + "\n"
    print(text)
    with open(os.path.join(args.output, "bench_quality.md"), "w") as f:
        f.write(text)
    with open(os.path.join(args.output, "bench_quality.json"), "w") as f:
        json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
