"""The paper's membrane case (§3.1, Figs. 9 and 10): two rectangular channels
separated by a flexible membrane, the membrane bulged by the pseudo-elastic
mesh motion until the motion fails, then reconnection on meshes of
intermediate quality.

1. The mesh: Examples/Data/membrane_channels.geo (gmsh), the box
   [0, 3] x [0, 2] x [0, 1] split at y = 1 by the membrane, a surface shared by
   both volumes (conforming). Cell array `Region`: 1 the lower channel, 2 the
   upper one.
2. The motion: the membrane's nodes are displaced normal to it,
   d_y = A sin(pi x / L) sin(pi z / W) (clamped at its rim), every outer wall 0;
   Pseudo-Elastic Deform (RigidLayers 2, `--rigid-layers`) moves the rest. The membrane bulges
   into the upper channel: the lower channel is stretched, the upper one
   compressed. A rises in steps of `--amplitude-step` until the motion fails:
   the first A whose mesh has an inverted tet (exact orientation test of
   Compute EE/NE Quality). That mesh is the "failed" one.
3. Meshes of intermediate quality by linear interpolation of the node
   positions between the original and the failed mesh (fractions
   `--fractions`); on each, Reconnect (DP Flips) with RegionArray Region and the
   default sweep 0.1 0.2 0.3 0.4; the tets below each threshold before and
   after, per channel (from Compute EE/NE Quality's EAS and `Region`; an
   inverted tet counts below every threshold, as in Reconnect's own counts),
   beside the paper's percentages (stretch 100/95/90/60, compression
   100/93/73/37). The fraction whose stretched-channel counts are nearest to
   Fig. 9's (1/179/1781/3635) is marked.
   Each mesh is reconnected twice: with the default properties (edge and
   multi-face removal) and with edge removal only (MultiFaceRemoval 0), the
   paper's reconnection.
4. Fig. 10: the gain of every change of that sweep (RecordChanges: the minimum
   EAS of the cavity after minus before) against the ring size of the removed
   edge, fig10.png (edge removal only, as the paper), fig10_default.png (the
   default sweep; multi-face removals by their face count).
5. The invariants: membrane nodes exactly at x + d (bit for bit), every tet in
   one channel only, the membrane (the faces between Region 1 and 2) the same
   before and after, Check Mesh Invariants (RegionArray Region) passed; the
   same for Local Remesh on the failed mesh when the plugin has it.

    pvpython Examples/membrane.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/membrane

Writes report.txt (everything printed) beside the pictures. The default size
(lc 0.07: 83,599 tets) takes about a minute; `--size 0.25` a few seconds. It ends
"membrane: all checks passed", or exits 1 listing each PROBLEM (77 when the plugin
has no Pseudo-Elastic Deform).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from localremesh_tools import meshes  # noqa: E402
from localremesh_tools.pipeline import (cell_array, fetch, field_array, has_filter, load_plugin,  # noqa: E402
                                        points_of, producer, tets_of)

GEO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "Data", "membrane_channels.geo")
LENGTH, HEIGHT, WIDTH = 3.0, 1.0, 1.0  # the .geo's defaults L, H, W
MEMBRANE, WALLS = 1, (2, 3, 4, 5, 6)  # its Physical Surfaces
STRETCHED, COMPRESSED = 1, 2  # Region of the lower and the upper channel
CHANNEL_NAMES = {STRETCHED: "stretch", COMPRESSED: "compress"}
THRESHOLDS = (0.1, 0.2, 0.3, 0.4)
PAPER_PERCENT = {"stretch": (100, 95, 90, 60), "compress": (100, 93, 73, 37)}
PAPER_FIG9 = (1, 179, 1781, 3635)  # stretched case: tets below each threshold before
ACCEPTABLE_EAS = 0.2  # §3.2: tets with EAS below this are degenerate
SKIPPED = 77  # exit code without Pseudo-Elastic Deform (ctest's SKIP_RETURN_CODE)


# --- the mesh -----------------------------------------------------------------------------------

def membrane_mesh(size, cache_dir):
    """(points, tets, region, membrane nodes, wall nodes) of the gmsh mesh of
    edge `size`, cached in cache_dir."""
    os.makedirs(cache_dir, exist_ok=True)
    msh = os.path.join(cache_dir, "membrane_%g.msh" % size)
    if not os.path.exists(msh):
        with open(GEO) as f:
            meshes.gmsh_mesh("lc = %r;\n" % size + f.read(), msh + ".part")
        os.replace(msh + ".part", msh)
    points, tets, region, triangles, tags = meshes.read_msh2(msh)
    membrane = np.unique(triangles[tags == MEMBRANE])
    walls = np.unique(triangles[np.isin(tags, WALLS)])
    assert set(np.unique(region)) == {STRETCHED, COMPRESSED}, "Physical Volumes 1 and 2 expected"
    return points, tets, region, membrane, walls


def grid_of(points, tets, region, displacement=None):
    from vtkmodules.util.numpy_support import numpy_to_vtk
    grid = meshes.to_unstructured_grid(points, tets)
    array = numpy_to_vtk(region.astype(np.int32), deep=True)
    array.SetName("Region")
    grid.GetCellData().AddArray(array)
    if displacement is not None:
        array = numpy_to_vtk(np.ascontiguousarray(displacement, dtype=np.float64), deep=True)
        array.SetName("Displacement")
        grid.GetPointData().AddArray(array)
    return grid


def prescribed_displacement(points, membrane, walls, amplitude):
    """The membrane bulges in +y, d = A sin(pi x/L) sin(pi z/W), clamped at its rim;
    every outer wall 0 (also the rim, where the sines give 1e-16, not 0)."""
    d = np.zeros_like(points)
    x, z = points[membrane, 0], points[membrane, 2]
    d[membrane, 1] = amplitude * np.sin(np.pi * x / LENGTH) * np.sin(np.pi * z / WIDTH)
    d[walls] = 0.0
    return d


# --- the motion ---------------------------------------------------------------------------------

RIGID_LAYERS = 2  # Pseudo-Elastic Deform's RigidLayers (--rigid-layers)


def deform(points, tets, region, displacement, rigid_layers=RIGID_LAYERS):
    """(moved points, the output) by Pseudo-Elastic Deform."""
    from paraview import simple
    source = producer(grid_of(points, tets, region, displacement))
    moved = simple.PseudoElasticDeform(Input=source, DisplacementArray=["POINTS", "Displacement"],
                                       RegionArray="Region", RigidLayers=rigid_layers)
    data = fetch(moved)
    return points_of(data), data


def quality(points, tets, region):
    """(EAS per tet, an inverted one at -1, i.e. below every threshold; Compute EE/NE Quality's output)."""
    from paraview import simple
    data = fetch(simple.ComputeEENEQuality(Input=producer(grid_of(points, tets, region))))
    return eas_of(data), data


def eas_of(data):
    eas = cell_array(data, "EAS").copy()
    eas[cell_array(data, "DegenerateType") == 5] = -1.0  # Inverted: as Reconnect counts it
    return eas


def find_failure(points, tets, region, membrane, walls, step, log, rigid_layers=RIGID_LAYERS):
    """Raises A by `step` until the moved mesh has an inverted tet. Returns
    (A, failed points, displacement) of that first failed motion."""
    log("amplitude search (failure: the first inverted tet; step %g):" % step)
    amplitude = 0.0
    while True:
        amplitude = round(amplitude + step, 10)
        if amplitude >= 2.0 * HEIGHT:
            raise RuntimeError("the motion did not fail below A = %g" % amplitude)
        d = prescribed_displacement(points, membrane, walls, amplitude)
        moved, _ = deform(points, tets, region, d, rigid_layers)
        eas, _ = quality(moved, tets, region)
        inverted = int(np.count_nonzero(eas < 0))
        log("  A = %.3f: min EAS %.4f, inverted %d" % (amplitude, eas.min(), inverted))
        if inverted > 0:
            return amplitude, moved, d


# --- the sweep ----------------------------------------------------------------------------------

def below(eas, region):
    """{region: [tets below each threshold]}"""
    return {r: [int(np.count_nonzero((region == r) & (eas < t))) for t in THRESHOLDS]
            for r in (STRETCHED, COMPRESSED)}


def reconnect(points, tets, region, multi_face=True):
    """Runs Reconnect (RegionArray Region, RecordChanges; MultiFaceRemoval on,
    the default, or off: edge removal only, as in the paper) on the mesh; returns a dict."""
    from paraview import simple
    source = producer(grid_of(points, tets, region))
    before_q = simple.ComputeEENEQuality(Input=source)
    flips = simple.ReconnectDPFlips(Input=source, RegionArray="Region", RecordChanges=1,
                                    MultiFaceRemoval=int(multi_face))
    after_q = simple.ComputeEENEQuality(Input=flips)
    before_data, after_data = fetch(before_q), fetch(after_q)
    flipped = fetch(flips)
    result = {
        "source": source, "proxy": flips, "data": flipped,
        "before": below(eas_of(before_data), cell_array(before_data, "Region")),
        "after": below(eas_of(after_data), cell_array(after_data, "Region")),
        "total_before": field_array(flipped, "TetsBelowThresholdBefore").astype(int).ravel().tolist(),
        "total_after": field_array(flipped, "TetsBelowThresholdAfter").astype(int).ravel().tolist(),
        "changes": {name: field_array(flipped, name) for name in
                    ("ChangeOperation", "ChangeSize", "ChangeQualityBefore", "ChangeQualityAfter")},
        "edge_hist": field_array(flipped, "EdgeRemovalsByRingSize").astype(int).ravel(),
        "face_hist": field_array(flipped, "FaceRemovalsByFaceCount").astype(int).ravel(),
    }
    # Our per-channel counts and Reconnect's own must agree.
    for key, total in (("before", "total_before"), ("after", "total_after")):
        mine = [a + b for a, b in zip(result[key][STRETCHED], result[key][COMPRESSED])]
        assert mine == result[total], "%s: per-channel %s, Reconnect %s" % (key, mine, result[total])
    return result


def percent(before, after):
    return [100.0 * (b - a) / b if b else float("nan") for b, a in zip(before, after)]


def nearest_to_fig9(runs):
    """The fraction whose stretched-channel counts before are nearest to Fig. 9's (log scale)."""
    def distance(run):
        counts = np.array(run[0]["before"][STRETCHED], dtype=float)
        return float(np.sum((np.log1p(counts) - np.log1p(PAPER_FIG9)) ** 2))
    # runs[fraction] = (default, edge removal only): the counts before are the same
    return min(runs, key=lambda f: distance(runs[f]))


def sweep_table(runs, chosen):
    """runs[fraction] = (default run, edge-removal-only run)."""
    def counts(c):
        return " / ".join(str(x) for x in c)

    def percents(before, after):
        return " / ".join("-" if np.isnan(p) else "%.0f" % p for p in percent(before, after))
    rows = ["| fraction | channel | below EAS 0.1 / 0.2 / 0.3 / 0.4 before | after Reconnect (default) | removed % "
            "| after, edge removal only | removed % | paper removed % |",
            "|---|---|---|---|---|---|---|---|"]
    for fraction in sorted(runs):
        default, edges = runs[fraction]
        for r in (STRETCHED, COMPRESSED):
            name = CHANNEL_NAMES[r]
            mark = "**" if fraction == chosen else ""
            rows.append("| %s%.2f%s | %s | %s | %s | %s | %s | %s | %s |" % (
                mark, fraction, mark, name, counts(default["before"][r]),
                counts(default["after"][r]), percents(default["before"][r], default["after"][r]),
                counts(edges["after"][r]), percents(edges["before"][r], edges["after"][r]),
                " / ".join(str(p) for p in PAPER_PERCENT[name])))
    rows.append("(paper, Fig. 9, stretched, edge removal only: before 1 / 179 / 1781 / 3635, after 0 / 9 / 181 / 1459; "
                "** = the fraction whose stretched-channel counts before are nearest to Fig. 9's)")
    return "\n".join(rows)


def change_positions(c):
    """x positions of the changes: ring size m for edge removals, 9 + k for multi-face removals of k faces."""
    return np.where(c["ChangeOperation"] == 0, c["ChangeSize"], 9 + c["ChangeSize"]).astype(float)


def fig10(run, png, title):
    """Fig. 10: (a) the gain of each change (the minimum EAS of its cavity after
    minus before; an inverted tet counts as EAS 0) against the ring size of the
    removed edge (or the face count of a multi-face removal), dashed at 0,
    dotted at 0.2; (b) the cavity's minimum before and after against the same,
    the solid line at the acceptable limit (EAS 0.2, §3.2's degenerate limit)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    c = run["changes"]
    before = np.maximum(c["ChangeQualityBefore"], 0.0)
    after = c["ChangeQualityAfter"]
    x = change_positions(c) + np.random.default_rng(0).uniform(-0.25, 0.25, len(before))
    edge = c["ChangeOperation"] == 0
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.8))
    ax = axes[0]
    for mask, colour, label in ((edge, "tab:blue", "edge removal"), (~edge, "tab:orange", "multi-face removal")):
        if np.any(mask):
            ax.scatter(x[mask], (after - before)[mask], s=7, alpha=0.5, color=colour, label=label)
    ax.axhline(0.0, color="k", linestyle="--", linewidth=1, label="ΔEAS 0: improved above")
    ax.axhline(0.2, color="k", linestyle=":", linewidth=1.5, label="ΔEAS 0.2")
    ax.set_ylabel("ΔEAS of the cavity minimum")
    ax.set_title("(a) gain of each change", fontsize=10)
    ax = axes[1]
    ax.scatter(x, before, s=7, facecolors="none", edgecolors="0.6", label="before")
    for mask, colour, label in ((edge, "tab:blue", "after (edge removal)"), (~edge, "tab:orange", "after (multi-face)")):
        if np.any(mask):
            ax.scatter(x[mask], after[mask], s=7, alpha=0.5, color=colour, label=label)
    ax.axhline(ACCEPTABLE_EAS, color="r", linestyle="-", linewidth=1.2,
               label="acceptable limit, EAS %.1f" % ACCEPTABLE_EAS)
    ax.set_ylabel("minimum EAS of the cavity")
    ax.set_title("(b) before and after", fontsize=10)
    ticks = sorted(set(change_positions(c).astype(int)))
    for ax in axes:
        ax.set_xticks(ticks)
        ax.set_xticklabels(["m=%d" % t if t < 9 else "k=%d" % (t - 9) for t in ticks], fontsize=8)
        ax.set_xlabel("ring size m of the removed edge / faces k of a multi-face removal")
        ax.legend(fontsize=7, loc="best")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def fig10_summary(run):
    c = run["changes"]
    gain = c["ChangeQualityAfter"] - np.maximum(c["ChangeQualityBefore"], 0.0)
    lines = ["| change | size | count | median ΔEAS | ΔEAS > 0.1 | ΔEAS > 0.2 |", "|---|---|---|---|---|---|"]
    for op, name in ((0, "edge removal m"), (1, "multi-face k")):
        for size in sorted(set(int(s) for s in c["ChangeSize"][c["ChangeOperation"] == op])):
            g = gain[(c["ChangeOperation"] == op) & (c["ChangeSize"] == size)]
            lines.append("| %s | %d | %d | %.3f | %d | %d |" % (
                name, size, g.size, np.median(g), np.count_nonzero(g > 0.1), np.count_nonzero(g > 0.2)))
    lines.append("all changes: %d, ΔEAS > 0.2: %d (%.0f%%)" % (
        gain.size, np.count_nonzero(gain > 0.2), 100.0 * np.count_nonzero(gain > 0.2) / max(gain.size, 1)))
    return "\n".join(lines)


# --- the invariants -----------------------------------------------------------------------------

def check_regions(before_points, before_tets, before_region, after_points, after_tets, after_region,
                  original_id=None):
    """Every tet of the result in one channel (its kept nodes were all nodes of
    that channel's tets), each channel's volume kept, the membrane (the faces
    between Region 1 and 2) the same faces, by input node id, with its nodes
    bit for bit where they were. original_id: the input id of each output node
    (-1 new); none: the same nodes. Returns a list of problems."""
    problems = []
    ids = np.arange(len(after_points)) if original_id is None else original_id
    for r in (STRETCHED, COMPRESSED):
        allowed = np.zeros(len(before_points), dtype=bool)
        allowed[before_tets[before_region == r].ravel()] = True
        kept = ids[after_tets[after_region == r]]
        if not np.all(allowed[kept[kept >= 0]]):
            problems.append("Region %d: a tet with a node only the other channel had" % r)
        v0 = meshes.signed_volumes(before_points, before_tets[before_region == r]).sum()
        v1 = meshes.signed_volumes(after_points, after_tets[after_region == r]).sum()
        if abs(v1 - v0) > 1e-12 * abs(v0):
            problems.append("Region %d: volume %r -> %r" % (r, v0, v1))
    f0 = meshes.interface_faces(before_tets, before_region)
    local = meshes.interface_faces(after_tets, after_region)
    f1 = np.sort(ids[local], axis=1)
    f1 = f1[np.lexsort(f1.T[::-1])]
    if f0.shape != f1.shape or not np.array_equal(f0, f1):
        problems.append("the membrane's faces changed (%d -> %d faces)" % (len(f0), len(f1)))
    nodes = np.unique(local)
    if np.any(ids[nodes] < 0) or not np.array_equal(after_points[nodes], before_points[ids[nodes]]):
        problems.append("a membrane node moved or is new")
    return problems


def check_invariants(before_proxy, after_proxy, **extra):
    from paraview import simple
    data = fetch(simple.CheckMeshInvariants(Input=before_proxy, Result=after_proxy, RegionArray="Region", **extra))
    fd = data.GetFieldData()
    text = fd.GetAbstractArray("InvariantViolations")
    violations = [text.GetValue(i) for i in range(text.GetNumberOfValues())]
    return fd.GetArray("InvariantsPassed").GetValue(0) == 1, violations


# --- main ---------------------------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True, help="LocalRemesh.so")
    parser.add_argument("--output", required=True, help="folder for the report, fig10.png and the meshes")
    parser.add_argument("--size", type=float, default=0.07, help="gmsh edge length (lc); 0.07: 83,599 tets")
    parser.add_argument("--amplitude-step", type=float, default=0.05, help="step of A in the failure search")
    parser.add_argument("--fractions", default="0.5,0.6,0.7,0.8,0.9,1.0",
                        help="interpolation fractions between the original (0) and the failed (1) mesh")
    parser.add_argument("--rigid-layers", type=int, default=RIGID_LAYERS, help="Pseudo-Elastic Deform's RigidLayers")
    parser.add_argument("--save", action="store_true", help="also write the original, failed and repaired .vtu")
    args = parser.parse_args()
    from paraview import simple
    load_plugin(args.plugin)
    os.makedirs(args.output, exist_ok=True)
    report = open(os.path.join(args.output, "report.txt"), "w")

    def log(text):
        print(text)
        report.write(text + "\n")
        report.flush()

    if not has_filter("PseudoElasticDeform"):
        print("membrane: skipped, the plugin has no PseudoElasticDeform")
        raise SystemExit(SKIPPED)
    points, tets, region, membrane, walls = membrane_mesh(args.size, args.output)
    log("membrane mesh (lc %g): %d nodes, %d tets (%d in the lower channel, %d in the upper), "
        "%d membrane nodes" % (args.size, len(points), len(tets), np.count_nonzero(region == STRETCHED),
                               np.count_nonzero(region == COMPRESSED), len(membrane)))
    eas0, _ = quality(points, tets, region)
    log("original: min EAS %.4f, below 0.1/0.2/0.3/0.4: %s" % (
        eas0.min(), " / ".join(str(c) for c in np.array(list(below(eas0, region).values())).sum(axis=0))))

    amplitude, failed, d = find_failure(points, tets, region, membrane, walls, args.amplitude_step, log,
                                         args.rigid_layers)
    problems = []
    # The prescribed nodes land where they were sent, bit for bit.
    prescribed = np.union1d(membrane, walls)
    if not np.array_equal(failed[prescribed], points[prescribed] + d[prescribed]):
        problems.append("motion: prescribed nodes not exactly at x + d")
    log("failed at A = %g (%.0f%% of the channel height): the first inverted tet" % (amplitude, 100 * amplitude / HEIGHT))
    log("membrane nodes at x + d bit for bit: %s" % ("yes" if not problems else "NO"))

    runs = {}
    for fraction in [float(f) for f in args.fractions.split(",")]:
        moved = points + fraction * (failed - points)
        pair = []
        for multi_face in (True, False):
            run = reconnect(moved, tets, region, multi_face)
            after = run["data"]
            a_points, a_tets, a_region = points_of(after), tets_of(after), cell_array(after, "Region")
            found = check_regions(moved, tets, region, a_points, a_tets, a_region)
            passed, violations = check_invariants(run["source"], run["proxy"])
            if not passed:
                found += ["Check Mesh Invariants: " + v for v in violations]
            if not np.array_equal(a_points, moved):
                found.append("Reconnect moved a node")
            n_changes = len(run["changes"]["ChangeSize"])
            if n_changes != run["edge_hist"].sum() + run["face_hist"].sum():
                found.append("RecordChanges: %d records, %d changes" % (
                    n_changes, run["edge_hist"].sum() + run["face_hist"].sum()))
            kind = "default" if multi_face else "edge removal only"
            problems += ["fraction %g, %s: %s" % (fraction, kind, p) for p in found]
            log("fraction %.2f, %s: %d changes; regions apart and membrane unchanged: %s; "
                "Check Mesh Invariants: %s" % (fraction, kind, n_changes, "yes" if not found else "NO",
                                               "passed" if passed else "FAILED"))
            pair.append(run)
        runs[fraction] = tuple(pair)

    chosen = nearest_to_fig9(runs)
    log("\nthe reconnection sweep (Reconnect (DP Flips), RegionArray Region, sweep 0.1 0.2 0.3 0.4), per channel:")
    log(sweep_table(runs, chosen))
    for run, name, what in ((runs[chosen][1], "fig10.png", "edge removal only, as in the paper"),
                            (runs[chosen][0], "fig10_default.png", "default: edge and multi-face removal")):
        png = os.path.join(args.output, name)
        fig10(run, png, "membrane case, fraction %.2f of the failed motion (A = %g), %s" % (chosen, amplitude, what))
        log("\nFig. 10 (fraction %.2f, %s): ΔEAS of each change by its size" % (chosen, what))
        log(fig10_summary(run))
        log("wrote %s" % png)

    if has_filter("LocalRemesh"):
        source = producer(grid_of(failed, tets, region))
        remeshed = simple.LocalRemesh(Input=source, RegionArray="Region")
        data = fetch(remeshed)
        r_points, r_tets, r_region = points_of(data), tets_of(data), cell_array(data, "Region")
        ids_array = data.GetPointData().GetArray("OriginalPointId")
        from vtkmodules.util.numpy_support import vtk_to_numpy
        ids = vtk_to_numpy(ids_array).astype(np.int64) if ids_array is not None else None
        found = check_regions(failed, tets, region, r_points, r_tets, r_region, ids)
        passed, violations = check_invariants(source, remeshed, AllowMovedNodes=1)
        if not passed:
            found += ["Check Mesh Invariants: " + v for v in violations]
        eas_r = eas_of(fetch(simple.ComputeEENEQuality(Input=remeshed)))
        problems += ["Local Remesh: " + p for p in found]
        eas_f, _ = quality(failed, tets, region)
        log("\nLocal Remesh on the failed mesh (RegionArray Region): %d -> %d tets, min EAS %.4f -> %.4f, inverted "
            "%d -> %d; membrane and regions kept: %s; Check Mesh Invariants (moved nodes allowed): %s"
            % (len(tets), len(r_tets), eas_f.min(), eas_r.min(), np.count_nonzero(eas_f < 0),
               np.count_nonzero(eas_r < 0), "yes" if not found else "NO", "passed" if passed else "FAILED"))
        before_f, after_r = below(eas_f, region), below(eas_r, r_region)
        for r in (STRETCHED, COMPRESSED):
            log("  %s channel, below EAS 0.1 / 0.2 / 0.3 / 0.4: %s -> %s" % (
                CHANNEL_NAMES[r], " / ".join(map(str, before_f[r])), " / ".join(map(str, after_r[r]))))
    else:
        log("\nLocal Remesh: not in this plugin yet (skipped)")

    if args.save:
        for name, pts in (("original", points), ("failed", failed)):
            meshes.write_vtu(grid_of(pts, tets, region), os.path.join(args.output, "membrane_%s.vtu" % name))
    if problems:
        for p in problems:
            log("PROBLEM: " + p)
        raise SystemExit("membrane: %d problems" % len(problems))
    log("membrane: all checks passed")


if __name__ == "__main__":
    main()
