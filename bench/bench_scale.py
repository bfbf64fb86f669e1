"""Benchmark: time and memory against mesh size. The sheared gmsh cube of the
Remove benchmark at about 100k, 300k, 1M, 2M and 5M tets (deterministic
meshes); on each, in a fresh pvpython process: Compute EE/NE Quality, Reconnect,
Remove Degenerate Tets (on Reconnect's output) and Local Remesh (on the
deformed cube), each timed and with the rise of the process's peak memory over
its resident size before (freed memory handed back first: malloc_trim). Then
the slope of log(time) against log(tets) fitted over the sizes, a log-log plot
(scale.png), and 1 against 2 threads (Sequential against STDThread) on the
1M cube. Writes bench_scale.md, .json and scale.png to --output.

    pvpython bench/bench_scale.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/bench
"""
import argparse
import ctypes
import datetime
import json
import os
import subprocess
import time

import numpy as np

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
from localremesh_tools import meshes  # noqa: E402

# gmsh edge lengths of the unit cube: tets grow as edge^-3 (0.0165: 1.01M tets)
SIZES = {"100k": 0.0355, "300k": 0.0247, "1M": 0.0165, "2M": 0.0131, "5M": 0.00965}
STAGES = ("Compute EE/NE Quality", "Reconnect", "Remove Degenerate Tets", "Local Remesh")


def measure(update):
    """(seconds, MiB the peak rose above the resident size before) of update()."""
    ctypes.CDLL("libc.so.6").malloc_trim(0)
    box = {}

    def run():
        start = time.perf_counter()
        update()
        box["seconds"] = time.perf_counter() - start

    memory = benchlib.peak_extra_mib(run)
    return box["seconds"], memory["extra_mib"]


def child(args):
    """One size, one backend: every stage, as JSON on the last line of stdout."""
    from paraview import simple
    from vtkmodules.vtkCommonCore import vtkSMPTools
    benchlib.pipeline.load_plugin(args.plugin)
    vtkSMPTools.SetBackend(args.backend)
    points, tets = meshes.cube_mesh(args.size, "shear", os.path.join(args.output, "cache"))
    source = benchlib.pipeline.producer(meshes.to_unstructured_grid(points, tets))
    quality = simple.ComputeEENEQuality(Input=source)
    reconnect = simple.ReconnectDPFlips(Input=source)
    remove = simple.RemoveDegenerateTets(Input=reconnect)
    remesh = simple.LocalRemesh(Input=source, **{name: float(value) for name, value in
                                                 (item.split("=", 1) for item in args.remesh_property)})
    result = {"tets": int(len(tets)), "nodes": int(len(points)), "backend": vtkSMPTools.GetBackend(),
              "threads": vtkSMPTools.GetEstimatedNumberOfThreads(), "stages": {}}
    for name, proxy in zip(STAGES, (quality, reconnect, remove, remesh)):
        seconds, mib = measure(proxy.UpdatePipeline)
        result["stages"][name] = {"seconds": seconds, "extra_mib": mib}
        if proxy is not reconnect:  # (Remove reads Reconnect's output)
            simple.Delete(proxy)
        if proxy is remove:
            simple.Delete(reconnect)
    result["peak_mib"] = benchlib.status_kib("VmHWM") / 1024.0
    print(json.dumps(result))


def run_child(args, size, backend):
    command = ["pvpython", os.path.abspath(__file__), "--child", "--plugin", args.plugin, "--output", args.output,
               "--size", repr(size), "--backend", backend]
    command += ["--remesh-property=" + item for item in args.remesh_property]
    out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def plot(results, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5))
    tets = [r["tets"] for r in results]
    for name in STAGES:
        ax.loglog(tets, [r["stages"][name]["seconds"] for r in results], "o-", label=name)
    ax.set_xlabel("tets")
    ax.set_ylabel("seconds (2 threads)")
    ax.set_title("Time against size: the sheared gmsh cube")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=100)


def main():
    parser = benchlib.arguments(__doc__)
    parser.add_argument("--sizes", default=",".join(SIZES), help="of " + ", ".join(SIZES))
    parser.add_argument("--threads-at", default="1M", help="the size of the 1 against 2 threads run (none: no such run)")
    parser.add_argument("--remesh-property", action="append", default=[], metavar="NAME=NUMBER",
                        help="a Local Remesh property other than its default, e.g. PolishBelow=0; repeatable")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--size", type=float, help=argparse.SUPPRESS)
    parser.add_argument("--backend", default="STDThread", help=argparse.SUPPRESS)
    args, _ = benchlib.start(parser, load_plugin=False, set_backend=False)  # (each size runs in a child)
    if args.child:
        child(args)
        return
    labels = [s for s in args.sizes.split(",") if s]
    results = []
    for label in labels:
        results.append(run_child(args, SIZES[label], "STDThread"))
        print(label, json.dumps(results[-1]), flush=True)
    one = run_child(args, SIZES[args.threads_at], "Sequential") if args.threads_at in SIZES else None
    two = results[labels.index(args.threads_at)] if args.threads_at in labels else None
    if one and not two:
        two = run_child(args, SIZES[args.threads_at], "STDThread")

    tets = np.array([r["tets"] for r in results], dtype=float)
    lines = ["# Time and memory against size", "",
             "Command: `pvpython bench/bench_scale.py --plugin ... --sizes %s --threads-at %s%s` (%s UTC, %d cores). "
             "The sheared gmsh cube; each size in a fresh process, STDThread backend (%d threads)." % (
                 args.sizes, args.threads_at, "".join(" --remesh-property " + p for p in args.remesh_property), datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), os.cpu_count(),
                 results[0]["threads"]), "",
             "| tets | nodes | " + " | ".join("%s s / MiB" % s for s in STAGES) + " | process peak MiB | KiB per tet |",
             "|---|---|" + "---|" * len(STAGES) + "---|---|"]
    for r in results:
        cells = ["%.2f / %.0f" % (r["stages"][s]["seconds"], r["stages"][s]["extra_mib"]) for s in STAGES]
        lines.append("| %s | %s | %s | %.0f | %.2f |" % (format(r["tets"], ","), format(r["nodes"], ","),
                                                         " | ".join(cells), r["peak_mib"],
                                                         1024.0 * r["peak_mib"] / r["tets"]))
    slopes = {}
    if len(results) > 1:
        for s in STAGES:
            seconds = np.array([r["stages"][s]["seconds"] for r in results])
            slopes[s] = float(np.polyfit(np.log(tets), np.log(seconds), 1)[0])
        lines += ["", "Fitted slope of log(seconds) against log(tets), %s to %s: " % (labels[0], labels[-1]) +
                  ", ".join("%s %.2f" % (s, slopes[s]) for s in STAGES) + "."]
    if one and two:
        lines += ["", "Threads on the %s cube (%s tets): " % (args.threads_at, format(one["tets"], ",")) +
                  ", ".join("%s %.2f s with 1, %.2f s with %d (%.2fx)" % (
                      s, one["stages"][s]["seconds"], two["stages"][s]["seconds"], two["threads"],
                      one["stages"][s]["seconds"] / two["stages"][s]["seconds"]) for s in STAGES) + "."]
    lines += ["", "Seconds: wall time of each filter's update (conversion to and from VTK included). MiB: the rise "
              "of the process's peak resident size over its resident size before the stage (the input, and what "
              "the earlier stages' outputs still hold); process peak: the largest resident size of the whole "
              "process (pvpython, ParaView, the input and every output)."]
    benchlib.write_report(args.output, "bench_scale.md", lines)
    with open(os.path.join(args.output, "bench_scale.json"), "w") as f:
        json.dump({"results": results, "one_thread": one, "slopes": slopes}, f, indent=1)
    if len(results) > 1:
        plot(results, os.path.join(args.output, "scale.png"))


if __name__ == "__main__":
    main()
