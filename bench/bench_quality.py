"""Benchmark: Compute EE/NE Quality (all 11 measures + classification) against
ParaView's own Mesh Quality computing one tet measure, same input, same
pvpython process, for each vtkSMPTools backend. Peak memory of each filter is
measured in a child process of its own (ru_maxrss cannot be reset).

    pvpython bench/bench_quality.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Examples"))
import meshes  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.vtkCommonCore import vtkSMPTools  # noqa: E402

PEERS = {
    "ours": lambda src: simple.ComputeEENEQuality(Input=src),
    "MeshQuality(RadiusRatio)": lambda src: simple.MeshQuality(Input=src, TetQualityMeasure="Radius Ratio"),
    "MeshQuality(Shape)": lambda src: simple.MeshQuality(Input=src, TetQualityMeasure="Shape"),
}


def source_for(args):
    points, tets = meshes.cube_mesh(args.size, args.deform, args.output)
    src = simple.TrivialProducer()
    src.GetClientSideObject().SetOutput(meshes.to_unstructured_grid(points, tets))
    src.UpdatePipeline()
    return src, len(points), len(tets)


def best_time(proxy, repeat):
    times = []
    for _ in range(repeat):
        proxy.GetClientSideObject().Modified()
        start = time.perf_counter()
        proxy.UpdatePipeline()
        times.append(time.perf_counter() - start)
    return min(times)


def peak_memory_child(args):
    """In a child: the filter's peak RSS above the loaded mesh, in MiB."""
    src, _, _ = source_for(args)
    base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    PEERS[args.child](src).UpdatePipeline()
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print(json.dumps({"mesh_mib": base / 1024.0, "extra_mib": (peak - base) / 1024.0}))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--output", default="bench-output")
    parser.add_argument("--size", type=float, default=0.0165, help="gmsh edge length (0.0165: ~1M tets)")
    parser.add_argument("--deform", default="compress")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    simple.LoadPlugin(args.plugin, remote=False, ns=vars(simple))
    if args.child:
        return peak_memory_child(args)

    src, npoints, ntets = source_for(args)
    results = {"points": npoints, "tets": ntets, "deformation": args.deform, "seconds": {}}
    for backend in ["Sequential", "STDThread"]:
        vtkSMPTools.SetBackend(backend)
        for name, make in PEERS.items():
            proxy = make(src)
            results["seconds"]["%s/%s" % (name, backend)] = best_time(proxy, args.repeat)
            simple.Delete(proxy)
    memory = {}
    for name in PEERS:
        out = subprocess.run(["pvpython", os.path.abspath(__file__), "--plugin", args.plugin,
                              "--output", args.output, "--size", str(args.size), "--deform", args.deform,
                              "--child", name], capture_output=True, text=True, check=True).stdout
        memory[name] = json.loads(out.strip().splitlines()[-1])
    results["memory_mib"] = memory

    s = results["seconds"]
    lines = ["# Compute EE/NE Quality vs Mesh Quality: %d tets, %d points (gmsh cube, %s)" %
             (ntets, npoints, args.deform),
             "", "| filter | backend | seconds | ours / this | peak extra MiB |", "|---|---|---|---|---|"]
    for backend in ["Sequential", "STDThread"]:
        ours = s["ours/" + backend]
        for name in PEERS:
            t = s["%s/%s" % (name, backend)]
            lines.append("| %s | %s | %.3f | %.2f | %.0f |" % (name, backend, t, ours / t,
                                                              memory[name]["extra_mib"]))
    lines += ["", "mesh alone: %.0f MiB resident; threads: %d (STDThread)" %
              (memory["ours"]["mesh_mib"], os.cpu_count())]
    text = "\n".join(lines) + "\n"
    print(text)
    with open(os.path.join(args.output, "bench_quality.md"), "w") as f:
        f.write(text)
    with open(os.path.join(args.output, "bench_quality.json"), "w") as f:
        json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
