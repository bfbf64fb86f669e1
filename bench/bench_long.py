"""The long oscillating benchmark (issue 21, item 4): Examples/oscillating.py at
the bench size (gmsh edge 0.157: ~20k tets), the sphere oscillating along the
duct at 5 element sizes, 10 periods at 20 and at 40 steps a period (200 and
400 steps), in one run, for each way of making a step (--substeps): "off",
Pseudo-Elastic Deform then Local Remesh, and "auto", Local Remesh with the
motion inside in automatic parts; the same motion without remeshing beside it. The claim checked:
every step valid (no inverted tet, by the filter and by signed volumes, and no
Type I-IV tet with an interior node). Reported: the drift of the last period
against the first (min dihedral, mean EAS, seconds a step) and the node count.
Writes bench_long.md (a markdown table for bench/RESULTS-long.md) and
bench_long.json to --output; exit status 1 when the claim fails.

    pvpython bench/bench_long.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/bench
"""
import datetime
import json
import os
import sys
import time

import benchlib  # (first: it puts tools/, Examples/ and build/python on sys.path)
import oscillating  # noqa: E402


def row(steps_per_period, substeps, records, d, seconds):
    bad = d["invalid_steps"]
    worst = lambda key: max(r["remesh"][key] for r in records[1:])
    return ("| %d | %s | %.2f / %d | %d | **%s** | %s | %d / %d | %d | %.2f -> %.2f (%.3f) | %.4f -> %.4f (%+.4f) | %d (%+.2f%%; "
            "%+.1f .. %+.1f%%) | %.3f | %.3f | %.2f | %.2f / %d | %.0f |" % (
                steps_per_period, substeps, d["mean_parts"], d["most_parts"], len(records) - 1,
                "yes" if not bad else "NO: %d steps" % len(bad),
                bad[0] if bad else "-", worst("inverted"), worst("inverted_volume"), worst("degenerate_interior"),
                d["min_dihedral_first"], d["min_dihedral_last"], d["min_dihedral_ratio"], d["mean_eas_first"],
                d["mean_eas_last"], d["mean_eas_difference"], d["nodes_end"], d["nodes_change_percent"],
                d["nodes_range_percent"][0], d["nodes_range_percent"][1], d["step_seconds_first"],
                d["step_seconds_last"], d["step_seconds_ratio"], d["noremesh_min_dihedral_last"],
                d["noremesh_worst_inverted"], seconds))


def main():
    parser = benchlib.arguments(__doc__, size=(0.157, "gmsh edge (0.157: ~20k tets)"), backend="vtkSMPTools backend")
    parser.add_argument("--periods", type=int, default=10)
    parser.add_argument("--steps-per-period", default="20,40", help="one run for each, comma separated")
    parser.add_argument("--amplitude", type=float, default=5.0, help="in element sizes")
    parser.add_argument("--substeps", default="off,auto",
                        help="Examples/oscillating.py's --substeps, one run for each, comma separated")
    args, _ = benchlib.start(parser, load_plugin=False)  # (the backend set; the loop loads the plugin)
    from vtkmodules.vtkCommonCore import vtkSMPTools
    runs, rows = {}, []
    for steps in [int(s) for s in args.steps_per_period.split(",")]:
        for substeps in args.substeps.split(","):
            name = "long_%d" % steps if substeps == "off" else "long_%d_%s" % (steps, substeps)
            run_args = oscillating.parser().parse_args(
                ["--plugin", args.plugin, "--output", os.path.join(args.output, name), "--size",
                 repr(args.size), "--periods", str(args.periods), "--steps-per-period", str(steps),
                 "--amplitude", repr(args.amplitude), "--substeps", substeps])
            start = time.perf_counter()
            records, d = oscillating.run(run_args)
            seconds = time.perf_counter() - start
            runs[name] = dict(drift=d, steps=records, seconds=seconds)
            rows.append(row(steps, substeps, records, d, seconds))
    s = records[0]["remesh"]
    lines = ["# Long oscillating loop: sphere in a duct, 10 periods, the mesh moved and remeshed every step", "",
             "Command: `pvpython bench/bench_long.py --plugin ... --size %g --periods %d --steps-per-period %s "
             "--amplitude %g --substeps %s` (%s UTC, vtkSMPTools backend %s, %d cores)" % (
                 args.size, args.periods, args.steps_per_period, args.amplitude, args.substeps,
                 datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), vtkSMPTools.GetBackend(), os.cpu_count()),
             "", "Start: %d nodes, %d tets, min dihedral %.2f, mean EAS %.3f. Sphere centre x = %g + %.4g "
             "sin(2 pi step / steps a period) (%g element sizes; %.1f element sizes clear of the inlet and outlet)." % (
                 s["nodes"], s["tets"], s["min_dihedral"], s["mean_eas"], oscillating.CENTRE_X,
                 args.amplitude * args.size, args.amplitude,
                 (oscillating.INLET_GAP - args.amplitude * args.size) / args.size),
             "",
             "| steps a period | substeps | parts a step (mean / most) | steps | every step valid | first invalid step | inverted at worst (filter / "
             "signed volumes) | Type I-IV with an interior node at worst | min dihedral, first -> last period (ratio) "
             "| mean EAS, first -> last period (difference) | nodes at the end (change; range over the run) "
             "| s a step, first period | s a step, last period | last / first | no remeshing, last period: min "
             "dihedral / inverted at worst | run s |",
             "|" + "---|" * 16] + rows + [
             "", "Per period: min dihedral the least of its steps, mean EAS the mean of its steps' means, seconds a "
             "step the mean of Pseudo-Elastic Deform + Local Remesh (substeps off: two stages; auto: Local Remesh with "
             "DisplacementArray, the motion in parts with Local Remesh after each, one stage; wall time of each filter's update in this "
             "pvpython process, conversion included; one run each). Quality by Compute EE/NE Quality; inverted "
             "recounted by numpy (signed volume <= 0). No remeshing: Pseudo-Elastic Deform of the original mesh by "
             "the total displacement at that step. Run s: the whole run, quality and the no-remeshing branch "
             "included. Per-step tables: long_<steps>/report.txt, plots long_<steps>/long.png."]
    benchlib.write_report(args.output, "bench_long.md", lines)
    with open(os.path.join(args.output, "bench_long.json"), "w") as f:
        json.dump(runs, f, indent=1, default=float)
    print("wrote", os.path.join(args.output, "bench_long.md"))
    sys.exit(0 if all(not r["drift"]["invalid_steps"] for r in runs.values()) else 1)


if __name__ == "__main__":
    main()
