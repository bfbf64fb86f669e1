"""A long oscillating case: the sphere of Data/sphere_duct.geo, centred in the
duct, moving back and forth along it, x = 2 + A sin(2 pi t / T), for many
periods, the mesh moved and repaired every step as a solver's moving-mesh loop
would (issue 21, item 4: does the mesh drift, or break, over a long run?).

Each step (Examples/sphere_duct.py's loop): the sphere-surface nodes get the
step's displacement increment as the `Displacement` point array (walls zero,
rebuilt from the current mesh since Local Remesh renumbers nodes),
Pseudo-Elastic Deform moves the mesh, Local Remesh repairs it (`TargetSize`
carried from step 2 on), Compute EE/NE Quality measures it; inverted tets are
counted by the filter and again by numpy signed volumes. Beside it (unless
--no-remesh-compare) the same motion without remeshing: Pseudo-Elastic Deform
of the original mesh by the total displacement at that step.
--stiffening X is Pseudo-Elastic Deform's StiffeningExponent (RigidLayers 2
as ever). --substeps off (the default) makes a step two stages, Pseudo-Elastic
Deform and then Local Remesh; --substeps auto or K makes it one, Local Remesh
with the motion inside (DisplacementArray `Displacement`, Substeps 0 or K:
the step's motion in parts, Local Remesh after each; its inverted_after_deform
the tets the parts' moves inverted before their remeshing, summed).
Writes to --output: steps.json, report.txt (a table per step and the drift of
the last period against the first) and long.png. Exit code 0; the last line
says "valid: every step" or the first invalid step.

    pvpython Examples/oscillating.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so \\
        --output build/oscillating --size 0.2
"""
import argparse
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
import sphere_duct  # noqa: E402
from localremesh_tools import meshes  # noqa: E402
from localremesh_tools.pipeline import field, load_plugin  # noqa: E402

CENTRE_X = 2.0  # the middle of the 4-long duct: as far from the inlet as from the outlet
INLET_GAP = CENTRE_X - meshes.SPHERE_RADIUS  # sphere surface to inlet (and outlet) at rest


def position(step, steps_per_period, amplitude):
    return amplitude * np.sin(2.0 * np.pi * step / steps_per_period)


def figures(grid):
    """sphere_duct.quality's figures of a grid, with the inverted tets recounted
    from numpy signed volumes (V <= 0, as the filter's exact test counts them)."""
    f = sphere_duct.quality(grid)[1]
    f["inverted_volume"] = int(np.count_nonzero(meshes.signed_volumes(*meshes.grid_arrays(grid)) <= 0.0))
    return f


def invalid(rec):
    """Why a step's Local Remesh output is not valid ('' when it is)."""
    r = rec["remesh"]
    why = []
    if r["inverted"] or r["inverted_volume"]:
        why.append("%d inverted (numpy: %d)" % (r["inverted"], r["inverted_volume"]))
    if r["degenerate_interior"]:
        why.append("%d Type I-IV with an interior node" % r["degenerate_interior"])
    return ", ".join(why)


def oscillate(size, periods, steps_per_period, amplitude, cache_dir, compare=True, stiffening=0.0, substeps=None,
              remesh_properties=None):
    """The loop, amplitude in element sizes: yields one record per step, step 0
    (the gmsh mesh) first. A step is Deform (with StiffeningExponent
    `stiffening`) + Local Remesh, or with `substeps` (0: automatic) Local
    Remesh with the motion inside; `remesh_properties`: Local Remesh's, besides
    its defaults."""
    a = amplitude * size
    if a >= INLET_GAP:
        raise SystemExit("ERROR: amplitude %g (%g element sizes) reaches the inlet (%g away)" % (a, amplitude,
                                                                                                 INLET_GAP))
    loop = sphere_duct.SphereDuctLoop(size, periods * steps_per_period, 0.0, cache_dir, centre_x=CENTRE_X,
                                      deform_properties=dict(RigidLayers=2, StiffeningExponent=stiffening),
                                      substeps=substeps, remesh_properties=remesh_properties)
    start = dict(figures(loop.original), deform_seconds=0.0, remesh_seconds=0.0, inverted_after_deform=0)
    yield dict(step=0, period=0, centre_x=CENTRE_X, remesh=start, noremesh=dict(start) if compare else None)
    for step in range(1, periods * steps_per_period + 1):
        shift = position(step, steps_per_period, a) - position(step - 1, steps_per_period, a)
        result = loop.advance([shift, 0.0, 0.0])
        if substeps is None:  # Deform's InvertedTets (before, after the motion): what Local Remesh was given
            inverted_after_deform, parts = int(field(result["deformed"], "InvertedTets", (0,))[-1]), 1
            motion = result["deformed"]
        else:
            parts, inverted_after_deform = (int(v) for v in field(result["remeshed"], "Substeps"))
            motion = result["remeshed"]
        relaxed = int(field(motion, "RelaxedNodes", (0, 0))[1])
        rec = dict(step=step, period=(step - 1) // steps_per_period + 1, centre_x=float(loop.centre[0]),
                   remesh=dict(figures(result["remeshed"]), inverted_after_deform=inverted_after_deform, parts=parts,
                               relaxed=relaxed,
                               deform_seconds=result["deform_seconds"], remesh_seconds=result["remesh_seconds"]),
                   noremesh=None)
        del result  # its grids are not kept while the caller holds the record
        if compare:
            # The total displacement the sphere nodes got, summed as the loop summed it.
            still, seconds = loop.without_remeshing(loop.centre - loop.start_centre)
            rec["noremesh"] = dict(figures(still), deform_seconds=seconds)
        yield rec


def motion_label(substeps):
    if substeps is None:
        return "Pseudo-Elastic Deform, then Local Remesh"
    return "Local Remesh with the motion inside, Substeps %s" % ("automatic" if substeps == 0 else substeps)


def drift(records, stiffening=0.0, substeps=None):
    """The last period against the first (and the options the run used)."""
    first = [r for r in records if r["period"] == 1]
    last = [r for r in records if r["period"] == records[-1]["period"]]
    start = records[0]["remesh"]["nodes"]
    nodes = np.array([r["remesh"]["nodes"] for r in records[1:]], dtype=float)
    period_min = lambda p, b: min(r[b]["min_dihedral"] for r in p)
    period_eas = lambda p, b: float(np.mean([r[b]["mean_eas"] for r in p]))
    cost = lambda p: float(np.mean([r["remesh"]["deform_seconds"] + r["remesh"]["remesh_seconds"] for r in p]))
    d = dict(substeps=substeps, stiffening=stiffening,
             worst_inverted_after_deform=max(r["remesh"]["inverted_after_deform"] for r in records[1:]),
             most_parts=max(r["remesh"]["parts"] for r in records[1:]),
             mean_parts=float(np.mean([r["remesh"]["parts"] for r in records[1:]])),
             min_dihedral_first=period_min(first, "remesh"), min_dihedral_last=period_min(last, "remesh"),
             mean_eas_first=period_eas(first, "remesh"), mean_eas_last=period_eas(last, "remesh"),
             nodes_start=start, nodes_end=int(nodes[-1]), nodes_change_percent=100.0 * (nodes[-1] - start) / start,
             nodes_range_percent=[100.0 * (nodes.min() - start) / start, 100.0 * (nodes.max() - start) / start],
             step_seconds_first=cost(first), step_seconds_last=cost(last))
    d["min_dihedral_ratio"] = d["min_dihedral_last"] / d["min_dihedral_first"]
    d["mean_eas_difference"] = d["mean_eas_last"] - d["mean_eas_first"]
    d["step_seconds_ratio"] = d["step_seconds_last"] / d["step_seconds_first"]
    if records[-1]["noremesh"]:
        d["noremesh_min_dihedral_first"] = period_min(first, "noremesh")
        d["noremesh_min_dihedral_last"] = period_min(last, "noremesh")
        d["noremesh_worst_inverted"] = max(r["noremesh"]["inverted"] for r in records[1:])
        d["noremesh_worst_degenerate_interior"] = max(r["noremesh"]["degenerate_interior"] for r in records[1:])
    d["invalid_steps"] = [r["step"] for r in records[1:] if invalid(r)]
    return d


def verdict(records):
    bad = [r for r in records[1:] if invalid(r)]
    if not bad:
        return "valid: every step"
    return "first invalid step: %d (%s); %d of %d steps invalid" % (bad[0]["step"], invalid(bad[0]), len(bad),
                                                                     len(records) - 1)


def format_report(args, records, d):
    s = records[0]["remesh"]
    a = args.amplitude * args.size
    lines = ["Oscillating sphere in the duct: edge %g, %d periods x %d steps, x = %g + %.4g sin(2 pi step / %d) "
             "(amplitude %g element sizes; %.2f element sizes clear of the inlet and outlet at the extremes); "
             "a step: %s, stiffening exponent %g" % (
                 args.size, args.periods, args.steps_per_period, CENTRE_X, a, args.steps_per_period,
                 args.amplitude, (INLET_GAP - a) / args.size, motion_label(args.substeps), args.stiffening),
             "start: %d nodes, %d tets, min dihedral %.2f, mean EAS %.3f; 'interior' = with a node off the boundary; "
             "inverted: Compute EE/NE Quality / numpy signed volumes" % (s["nodes"], s["tets"], s["min_dihedral"],
                                                                          s["mean_eas"]),
             "",
             "| step | centre x | nodes (% start) | tets | inverted after Deform | inverted | Type I-IV (interior) "
             "| min dihedral | mean EAS | deform s | remesh s | no remeshing: inverted | Type I-IV (interior) "
             "| min dihedral | mean EAS |",
             "|" + "---|" * 15]
    for rec in records[1:]:
        r, n = rec["remesh"], rec["noremesh"]
        lines.append("| %d | %.4f | %d (%.1f%%) | %d | %d | %d / %d | %d (%d) | %.2f | %.3f | %.3f | %.3f | %s |%s" % (
            rec["step"], rec["centre_x"], r["nodes"], 100.0 * r["nodes"] / s["nodes"], r["tets"],
            r["inverted_after_deform"], r["inverted"],
            r["inverted_volume"], r["degenerate"], r["degenerate_interior"], r["min_dihedral"], r["mean_eas"],
            r["deform_seconds"], r["remesh_seconds"],
            "%d | %d (%d) | %.2f | %.3f" % (n["inverted"], n["degenerate"], n["degenerate_interior"],
                                           n["min_dihedral"], n["mean_eas"]) if n else "- | - | - | -",
            " **invalid**" if invalid(rec) else ""))
    return lines + [""] + summary(d)


def summary(d):
    lines = ["options: %s, stiffening exponent %g; at most %d inverted by the motion (before Local Remesh); "
             "parts a step: mean %.2f, most %d" % (motion_label(d["substeps"]), d["stiffening"],
                                                   d["worst_inverted_after_deform"], d["mean_parts"],
                                                   d["most_parts"]),
             "drift, last period against the first:",
             "  min dihedral %.2f -> %.2f deg (ratio %.3f)" % (d["min_dihedral_first"], d["min_dihedral_last"],
                                                              d["min_dihedral_ratio"]),
             "  mean EAS %.4f -> %.4f (difference %+.4f)" % (d["mean_eas_first"], d["mean_eas_last"],
                                                             d["mean_eas_difference"]),
             "  node count %d -> %d at the end (%+.2f%%; %+.2f%% .. %+.2f%% over the run)" % (
                 d["nodes_start"], d["nodes_end"], d["nodes_change_percent"], *d["nodes_range_percent"]),
             "  seconds of a step (deform + local remesh) %.3f -> %.3f (ratio %.2f)" % (
                 d["step_seconds_first"], d["step_seconds_last"], d["step_seconds_ratio"])]
    if "noremesh_min_dihedral_last" in d:
        lines.append("  without remeshing: min dihedral %.2f (first period) / %.2f (last), at worst %d inverted and "
                     "%d Type I-IV with an interior node" % (d["noremesh_min_dihedral_first"],
                                                            d["noremesh_min_dihedral_last"],
                                                            d["noremesh_worst_inverted"],
                                                            d["noremesh_worst_degenerate_interior"]))
    lines.append("invalid steps: %s" % (" ".join(map(str, d["invalid_steps"])) or "none"))
    return lines


def headroom(ax):
    """Room above the curves for the legend."""
    low, high = ax.get_ylim()
    ax.set_ylim(low, high + 0.4 * (high - low))


def plot(records, png, steps_per_period):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    blue, orange = sphere_duct.BLUE, sphere_duct.ORANGE
    steps = [r["step"] for r in records]
    compare = records[-1]["noremesh"] is not None
    get = lambda b, key: np.array([r[b][key] if r[b] else np.nan for r in records], dtype=float)
    fig, axes = plt.subplots(2, 2, figsize=(13, 8), sharex=True)
    ax = axes[0, 0]
    ax.plot(steps, get("remesh", "inverted"), "-", color=blue, label="Local Remesh: inverted")
    ax.plot(steps, get("remesh", "degenerate_interior"), ":", color=blue, label="Local Remesh: Type I-IV, interior")
    ax.plot(steps, get("remesh", "inverted_after_deform"), "--", color=sphere_duct.GREEN,
            label="inverted after Deform (before Local Remesh)")
    if compare:
        ax.plot(steps, get("noremesh", "inverted"), "-", color=orange, label="no remeshing: inverted")
        ax.plot(steps, get("noremesh", "degenerate_interior"), ":", color=orange,
                label="no remeshing: Type I-IV, interior")
    ax.set_yscale("symlog", linthresh=1)
    ax.set_ylim(-0.5, 30.0 * max(10.0, ax.get_ylim()[1]))  # room above the curves for the legend
    ax.set_title("inverted and degenerate tets with an interior node")
    ax = axes[0, 1]
    nodes = get("remesh", "nodes")
    ax.plot(steps, 100.0 * nodes / nodes[0], "-", color=blue, label="Local Remesh")
    if compare:
        ax.axhline(100.0, color=orange, ls="--", label="no remeshing (same nodes)")
    ax.set_title("node count, % of the start")
    ax = axes[1, 0]
    ax.plot(steps, get("remesh", "min_dihedral"), "-", color=blue, label="Local Remesh: min dihedral")
    if compare:
        ax.plot(steps, get("noremesh", "min_dihedral"), "-", color=orange, label="no remeshing: min dihedral")
    ax.set_ylabel("minimum dihedral angle (deg)")
    eas = ax.twinx()
    eas.plot(steps, get("remesh", "mean_eas"), "--", color=blue, label="Local Remesh: mean EAS")
    if compare:
        eas.plot(steps, get("noremesh", "mean_eas"), "--", color=orange, label="no remeshing: mean EAS")
    eas.set_ylabel("mean EAS")
    ax.set_title("minimum dihedral angle (solid) and mean EAS (dashed)")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = eas.get_legend_handles_labels()
    headroom(ax)
    headroom(eas)
    ax.legend(h1 + h2, l1 + l2, fontsize=7, ncol=2, loc="upper center", framealpha=0.85)
    ax = axes[1, 1]
    ax.plot(steps[1:], get("remesh", "deform_seconds")[1:], "-", color=blue, alpha=0.6, label="Deform")
    ax.plot(steps[1:], get("remesh", "remesh_seconds")[1:], "-", color=sphere_duct.GREEN, label="Local Remesh")
    if compare:
        ax.plot(steps[1:], get("noremesh", "deform_seconds")[1:], "-", color=orange, alpha=0.6,
                label="no remeshing: Deform of the original mesh")
    ax.set_title("seconds per step")
    for k, ax in enumerate(axes.ravel()):
        for end in range(0, steps[-1] + 1, steps_per_period):
            ax.axvline(end, color="0.85", lw=0.8, zorder=0)  # period boundaries: the sphere back at the centre
        ax.grid(True, alpha=0.3)
        if k in (1, 3):
            headroom(ax)
        if k != 2:
            ax.legend(fontsize=7, ncol=2, loc="upper center", framealpha=0.85)
        if k >= 2:
            ax.set_xlabel("step")
    fig.suptitle("Oscillating sphere in a duct: %d periods of %d steps" % (steps[-1] // steps_per_period,
                                                                          steps_per_period))
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)


def run(args):
    os.makedirs(args.output, exist_ok=True)
    load_plugin(args.plugin, sphere_duct.NEEDS)
    records = []
    for rec in oscillate(args.size, args.periods, args.steps_per_period, args.amplitude,
                         os.path.join(args.output, "gmsh"), not args.no_remesh_compare, args.stiffening,
                         args.substeps):
        records.append(rec)
        r, n = rec["remesh"], rec["noremesh"]
        print("step %d: x %.4f, %d nodes, inverted after Deform %d, inverted %d/%d, Type I-IV %d (interior %d), "
              "min dihedral %.2f, mean EAS %.3f, %.2f + %.2f s%s%s" % (
                  rec["step"], rec["centre_x"], r["nodes"], r["inverted_after_deform"], r["inverted"],
                  r["inverted_volume"], r["degenerate"], r["degenerate_interior"], r["min_dihedral"], r["mean_eas"],
                  r["deform_seconds"],
                  r["remesh_seconds"], " | no remeshing: inverted %d, interior degenerate %d, min dihedral %.2f" % (
                      n["inverted"], n["degenerate_interior"], n["min_dihedral"]) if n and rec["step"] else "",
                  " INVALID" if rec["step"] and invalid(rec) else ""), flush=True)
    d = drift(records, args.stiffening, args.substeps)
    lines = format_report(args, records, d) + [verdict(records)]
    with open(os.path.join(args.output, "report.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(args.output, "steps.json"), "w") as f:
        json.dump(dict(drift=d, steps=records), f, indent=1, default=float)
    plot(records, os.path.join(args.output, "long.png"), args.steps_per_period)
    print("\n".join(summary(d)))
    print("wrote %s/report.txt steps.json long.png" % args.output)
    print(lines[-1])
    return records, d


def substeps_argument(text):
    """--substeps: None (off), 0 (auto) or K."""
    if text == "off":
        return None
    if text == "auto":
        return 0
    if text.isdigit() and 1 <= int(text) <= 16:
        return int(text)
    raise argparse.ArgumentTypeError("off, auto or 1-16, not %r" % text)


def parser():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--plugin", required=True, help="path of LocalRemesh.so")
    p.add_argument("--output", default="oscillating", help="folder for everything written")
    p.add_argument("--size", type=float, default=0.2, help="gmsh edge length (0.157: ~20k tets, 0.3: ~3,400)")
    p.add_argument("--periods", type=int, default=10)
    p.add_argument("--steps-per-period", type=int, default=20)
    p.add_argument("--amplitude", type=float, default=5.0, help="in element sizes (--size)")
    p.add_argument("--stiffening", type=float, default=0.0,
                   help="Pseudo-Elastic Deform's StiffeningExponent (0: off, up to 3)")
    p.add_argument("--substeps", type=substeps_argument, default=None,
                   help="off (default): Deform, then Local Remesh; auto or K (1-16): Local Remesh with the "
                        "motion inside, in automatic or K parts")
    p.add_argument("--no-remesh-compare", action="store_true",
                   help="skip the same motion without remeshing (Deform of the original mesh)")
    return p


if __name__ == "__main__":
    run(parser().parse_args())
