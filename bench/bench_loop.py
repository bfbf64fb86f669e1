"""The moving-mesh benchmark: the paper's Fig. 11 case at the target size. A
sphere in the 4 x 2 x 2 duct (gmsh edge 0.157: ~20k tets) travels 2.4 diameters
in 8 steps; every step Pseudo-Elastic Deform + Local Remesh of the current mesh
(Examples/sphere_duct.py's loop), against a global gmsh remesh of the same
domain with the sphere at the same place (gmsh -3 -nt 1, and gmsh's parallel
HXT on every core plus the solution's transfer onto its mesh by vtkProbeFilter:
the peer a user picks; gmsh's time is the wall time of the subprocess writing a
.msh), in one run; both measured by Compute EE/NE Quality,
and the same motion without remeshing beside them. The claim checked: every
step valid (no inverted tet, no degenerate tet with an interior node), node
count within 10% of the start, Check Mesh Invariants kept. Writes bench_loop.md (a markdown table) and
bench_loop.json to --output; exit status 1 when the claim fails.

    pvpython bench/bench_loop.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/bench

With --sizes, one run per mesh size in turn (size[:steps[:repeat]], e.g. 0.157,0.08:8:1,0.0426:3:1 for
~20k, ~140k and ~1M tets), the sphere moving --travel / --steps a step in each, each with its table, then a summary of the step's cost against the mesh size
(ours and HXT + transfer, per step) and its plot, bench_loop_scale.png.
"""
import argparse
import datetime
import json
import os
import sys
import time

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
import sphere_duct  # noqa: E402


def table(records, args, backend):
    first = records[0]["remesh"]
    lines = ["# Moving mesh: sphere in a duct, Deform + Local Remesh vs global gmsh remesh (-nt 1, and HXT)", "",
             "Command: `pvpython bench/bench_loop.py --plugin ... --size %g --steps %d --travel %g --split-above %g "
             "--collapse-below %g --max-iterations %d --repeat %d` (%s UTC, vtkSMPTools backend %s, %d cores; Local "
             "Remesh's size band %g / %g)" % (
                 args.size, args.steps, args.travel, args.split_above, args.collapse_below, args.max_iterations,
                 args.repeat,
                 datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), backend, os.cpu_count(),
                 records[-1]["remesh"]["band"][0], records[-1]["remesh"]["band"][1]),
             "", "Start: %d nodes, %d tets, min dihedral %.2f, min EAS %.3f. Sphere step %.4g (%.2f diameters, "
             "%.2f edge lengths)." % (first["nodes"], first["tets"], first["min_dihedral"], first["min_eas"],
                                      records[0]["shift_step"], records[0]["shift_step"] / sphere_duct.DIAMETER,
                                      records[0]["shift_step"] / args.size),
             "",
             "| step | travel (D) | ours: nodes (% start) | tets | moved / created / deleted | Type I-IV (interior) "
             "| inverted | min dihedral | min / mean EAS | deform s | remesh s | ours s | gmsh: tets | Type I-IV | inverted "
             "| min dihedral | min / mean EAS | gmsh s | ours / gmsh | HXT: min dihedral | HXT s | transfer s "
             "| ours / (HXT + transfer) | no remeshing: Type I-IV | inverted | min dihedral |",
             "|" + "---|" * 26]
    for rec in records[1:]:
        r, g, h, n = rec["remesh"], rec["gmsh"], rec["hxt"], rec["noremesh"]
        ours = r["deform_seconds"] + r["remesh_seconds"]
        lines.append("| %d | %.2f | %d (%.1f%%) | %d | %d / %d / %d | %d (%d) | %d | %.2f | %.3f / %.3f | %.3f | "
                     "%.3f | **%.3f** | %d | %d | %d | %.2f | %.3f / %.3f | **%.3f** | %.2f | %.2f | **%.3f** | %.3f "
                     "| **%.2f** | %d | %d | %.2f |" % (
                         rec["step"], rec["travel"], r["nodes"], 100.0 * r["nodes"] / first["nodes"], r["tets"],
                         r["moved"], r["created"], r["deleted"], r["degenerate"], r["degenerate_interior"],
                         r["inverted"], r["min_dihedral"], r["min_eas"], r["mean_eas"], r["deform_seconds"],
                         r["remesh_seconds"], ours, g["tets"], g["degenerate"], g["inverted"], g["min_dihedral"],
                         g["min_eas"], g["mean_eas"], g["gmsh_seconds"], ours / g["gmsh_seconds"],
                         h["min_dihedral"], h["gmsh_seconds"], h["transfer_seconds"],
                         ours / (h["gmsh_seconds"] + h["transfer_seconds"]), n["degenerate"],
                         n["inverted"], n["min_dihedral"]))
    lines += ["", "Local Remesh per step: seconds by stage (inside the filter) and its size control "
              "(SplitAbove x / CollapseBelow x the target edge length):", "",
              "| step | Reconnect s | Remove s | Size s | Total s | iterations | splits | collapses | long edges left "
              "| short edges left | Pseudo-Elastic Deform: solver iterations | inverted after the motion "
              "| Deform: graph / assembly / set-up / solve / relaxation s |",
              "|" + "---|" * 13]
    for rec in records[1:]:
        r = rec["remesh"]
        stages = r["stage_seconds"] or (float("nan"),) * 4
        motion = r.get("deform_stage_seconds") or (float("nan"),) * 7
        lines.append("| %d | %.3f | %.3f | %.3f | %.3f | %d | %d | %d | %d | %d | %d (%s) | %d | %s |" % (
            rec["step"], stages[0], stages[1], stages[2], stages[3], r["iterations"], r["splits"], r["collapses"],
            r["long_left"], r["short_left"], r["deform_iterations"],
            "AMG" if r.get("deform_preconditioner") == 2 else "Jacobi", r["inverted_after_deform"],
            " / ".join("%.2f" % motion[k] for k in (0, 2, 3, 4, 5))))
    ours = sum(rec["remesh"]["deform_seconds"] + rec["remesh"]["remesh_seconds"] for rec in records[1:])
    gmsh = sum(rec["gmsh"]["gmsh_seconds"] for rec in records[1:])
    hxt = sum(rec["hxt"]["gmsh_seconds"] + rec["hxt"]["transfer_seconds"] for rec in records[1:])
    valid = all(rec["remesh"]["inverted"] == 0 and rec["remesh"]["degenerate_interior"] == 0
                for rec in records[1:])
    counts = all(abs(rec["remesh"]["nodes"] - first["nodes"]) <= 0.1 * first["nodes"] for rec in records[1:])
    kept = all(rec["remesh"].get("invariants") == "all kept" for rec in records[1:])
    touched = [100.0 * rec["remesh"]["touched"] / rec["remesh"]["nodes"] for rec in records[1:]]
    lines += ["", "Total over %d steps: ours (deform + local remesh) %.2f s, gmsh -nt 1 %.2f s (ours / gmsh %.2f), "
              "gmsh HXT on %d threads + the solution's transfer %.2f s (**ours / HXT %.2f**). Nodes touched by "
              "Local Remesh per step: %.1f-%.1f%%." % (
                  len(records) - 1, ours, gmsh, ours / gmsh, os.cpu_count(), hxt, ours / hxt, min(touched),
                  max(touched)),
              "Every step valid (no inverted tet, no Type I-IV tet with an interior node): **%s**; node count "
              "within 10%% of the start: **%s** (%d -> %d); Check Mesh Invariants on every Local Remesh step: "
              "**%s**." % ("yes" if valid else "NO", "yes" if counts else "NO", first["nodes"],
                           records[-1]["remesh"]["nodes"], "all kept" if kept else "BROKEN"),
              "", "Ours: wall time of each filter's update in this pvpython process (conversion to and from VTK "
              "included); gmsh: wall time of `gmsh -3 -nt 1` writing the .msh (Debian gmsh 4.8), its start-up "
              "included, and of `gmsh -3 -setnumber Mesh.Algorithm3D 10 -nt %d` (HXT, the parallel mesher a user "
              "who remeshes globally picks); transfer: vtkProbeFilter of the step's deformed mesh, every point "
              "array (the solution a global remesh must move), onto HXT's mesh; each the least of %d runs of the step (same input, same output), so that a moment's load "
              "on the machine does not decide a step. Quality of both by Compute EE/NE Quality (degenerate: "
              "EAS < 0.2, typed I-IV); Check Mesh Invariants (deformed mesh -> Local Remesh's output, moved nodes "
              "allowed) outside the timings. No remeshing: Pseudo-Elastic Deform of the original mesh by the total "
              "shift." % (os.cpu_count(), args.repeat)]
    return lines, valid and counts and kept


def scale_summary(runs):
    """The per-size summary: a step's cost for ours and for the peers, and the
    ratios to HXT + transfer (worst step and the whole run)."""
    lines = ["", "## A step's cost against the mesh size (ours: Deform + Local Remesh; the peer: gmsh HXT on %d "
             "threads + the solution's transfer)" % os.cpu_count(), "",
             "| gmsh edge | tets | steps | ours s per step (least-most) | of it Deform s | HXT s | transfer s "
             "| gmsh -nt 1 s | ours / (HXT + transfer) per step (least-most) | over the run | every step valid |",
             "|" + "---|" * 11]
    for size, records, ok in runs:
        steps = records[1:]
        ours = [r["remesh"]["deform_seconds"] + r["remesh"]["remesh_seconds"] for r in steps]
        peer = [r["hxt"]["gmsh_seconds"] + r["hxt"]["transfer_seconds"] for r in steps]
        ratios = [a / b for a, b in zip(ours, peer)]
        mean = lambda xs: sum(xs) / len(xs)  # noqa: E731
        lines.append("| %g | %d | %d | %.2f-%.2f | %.2f | %.2f | %.2f | %.2f | %.2f-%.2f | **%.2f** | %s |" % (
            size, records[0]["remesh"]["tets"], len(steps), min(ours), max(ours),
            mean([r["remesh"]["deform_seconds"] for r in steps]), mean([r["hxt"]["gmsh_seconds"] for r in steps]),
            mean([r["hxt"]["transfer_seconds"] for r in steps]), mean([r["gmsh"]["gmsh_seconds"] for r in steps]),
            min(ratios), max(ratios), sum(ours) / sum(peer), "yes" if ok else "NO"))
    return lines


def plot_scale(runs, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5))
    series = [("ours: Deform + Local Remesh", lambda r: r["remesh"]["deform_seconds"] + r["remesh"]["remesh_seconds"],
               "o", "#1f77b4"),
              ("of it Deform", lambda r: r["remesh"]["deform_seconds"], ".", "#aec7e8"),
              ("gmsh HXT + transfer", lambda r: r["hxt"]["gmsh_seconds"] + r["hxt"]["transfer_seconds"], "s", "#d62728"),
              ("gmsh HXT alone", lambda r: r["hxt"]["gmsh_seconds"], "^", "#ff9896"),
              ("gmsh -nt 1", lambda r: r["gmsh"]["gmsh_seconds"], "v", "#7f7f7f")]
    for label, value, marker, colour in series:
        xs, ys, means = [], [], []
        for _, records, _ in runs:
            tets = records[0]["remesh"]["tets"]
            values = [value(r) for r in records[1:]]
            xs += [tets] * len(values)
            ys += values
            means.append((tets, sum(values) / len(values)))
        ax.plot(xs, ys, marker, color=colour, alpha=0.5)
        ax.plot([m[0] for m in means], [m[1] for m in means], "-" + marker, color=colour, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("tets")
    ax.set_ylabel("seconds per step (dots: each step; line: mean)")
    ax.set_title("Sphere in a duct: a loop step against a global remesh")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main():
    parser = benchlib.arguments(__doc__, size=(0.157, "gmsh edge (0.157: ~20k tets)"), backend="vtkSMPTools backend")
    parser.add_argument("--steps", type=int, default=8)
    parser.add_argument("--travel", type=float, default=2.4, help="sphere travel in diameters")
    parser.add_argument("--split-above", type=float, default=0.0, help="Local Remesh's SplitAbove (0: its default)")
    parser.add_argument("--collapse-below", type=float, default=0.0,
                        help="Local Remesh's CollapseBelow (0: its default)")
    parser.add_argument("--max-iterations", type=int, default=0, help="Local Remesh's MaxIterations (0: its default)")
    parser.add_argument("--repeat", type=int, default=3,
                        help="seconds of each step, for ours and gmsh alike: the least of this many runs")
    parser.add_argument("--sizes", default="",
                        help="one run per size[:steps[:repeat]], comma-separated (default: --size --steps --repeat)")
    args, _ = benchlib.start(parser, load_plugin=False)  # (the backend set; the loop loads the plugin)
    from vtkmodules.vtkCommonCore import vtkSMPTools
    runs_asked = []
    for spec in filter(None, args.sizes.split(",")):
        parts = spec.split(":")
        runs_asked.append((float(parts[0]), int(parts[1]) if len(parts) > 1 else args.steps,
                           int(parts[2]) if len(parts) > 2 else args.repeat))
    runs_asked = runs_asked or [(args.size, args.steps, args.repeat)]
    lines, runs, all_ok = [], [], True
    for size, steps, repeat in runs_asked:
        travel = args.travel * steps / args.steps  # the same step in every run
        run_args = argparse.Namespace(**dict(vars(args), size=size, steps=steps, repeat=repeat, travel=travel))
        folder = os.path.join(args.output, "loop" if len(runs_asked) == 1 else "loop_%g" % size)
        loop_args = sphere_duct.parser().parse_args(
            ["--plugin", args.plugin, "--output", folder, "--size", repr(size), "--steps", str(steps),
             "--travel", repr(travel), "--split-above", repr(args.split_above),
             "--collapse-below", repr(args.collapse_below), "--max-iterations", str(args.max_iterations),
             "--no-pictures", "--no-series", "--check", "--hxt", "--repeat", str(repeat)])
        start = time.perf_counter()
        records = sphere_duct.run(loop_args)
        run_lines, ok = table(records, run_args, vtkSMPTools.GetBackend())
        run_lines.append("Whole run (with the no-remeshing branch, quality and gmsh): %.1f s."
                         % (time.perf_counter() - start))
        lines += run_lines + [""]
        runs.append((size, records, ok))
        all_ok = all_ok and ok
    lines += scale_summary(runs)
    if len(runs) > 1:
        plot_scale(runs, os.path.join(args.output, "bench_loop_scale.png"))
        lines += ["", "Plot: bench_loop_scale.png."]
    with open(os.path.join(args.output, "bench_loop.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(args.output, "bench_loop.json"), "w") as f:
        json.dump([dict(size=size, records=records) for size, records, _ in runs], f, indent=1, default=float)
    print("\n".join(lines))
    print("wrote", os.path.join(args.output, "bench_loop.md"))
    sys.exit(0 if all_ok else 1)


if __name__ == "__main__":
    main()
