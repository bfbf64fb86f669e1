"""The paper's Fig. 11 case (Moyle & Ventikos, Sec. 3.1): a sphere translating
along a square duct, the mesh moved with it and repaired locally every step.

Each step: the sphere-surface nodes are prescribed the step's shift, the duct's
walls zero (the `Displacement` point array, rebuilt from the current mesh since
Local Remesh renumbers nodes), Pseudo-Elastic Deform moves the mesh (rigid
layers next to the sphere), Local Remesh repairs it (its `TargetSize` carried
into the next step), Compute EE/NE Quality measures it. Beside it:
  - the same motion without remeshing: Pseudo-Elastic Deform of the original
    mesh by the total shift (same topology), to show it degrading and inverting;
  - (unless --no-gmsh) a global gmsh remesh of the domain with the sphere at the
    same place (gmsh -3 -nt 1 writing a .msh, timed as a subprocess), measured
    by the same quality filter.
Writes to --output: remesh.pvd / noremesh.pvd (+ their .vtu, coloured by
DegenerateType in ParaView), report.txt, steps.json, quality.png and (unless
--no-pictures, which needs an X server otherwise: xvfb-run) fig11_a/b/c.png.

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython Examples/sphere_duct.py \\
        --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/sphere_duct
"""
import argparse
import json
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
from localremesh_tools import meshes  # noqa: E402
from localremesh_tools.pipeline import (component_names, delete, field, load_plugin, producer,  # noqa: E402
                                        run_filter, save_vtu, write_pvd)

from paraview import simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid  # noqa: E402

DIAMETER = 2.0 * meshes.SPHERE_RADIUS
NEEDS = ("PseudoElasticDeform", "LocalRemesh", "ComputeEENEQuality")  # the filters of the loop
BLUE, ORANGE, GREEN = "#1f77b4", "#ff7f0e", "#2ca02c"


def quality(grid):
    """Compute EE/NE Quality of a grid: (its output, a dict of figures)."""
    source = producer(grid)
    measured = simple.ComputeEENEQuality(Input=source)
    out, seconds = run_filter(measured)
    delete(measured, source)
    points, tets = meshes.grid_arrays(out)
    kind = vtk_to_numpy(out.GetCellData().GetArray("DegenerateType"))
    interior = ~meshes.boundary_node_mask(tets, len(points))
    with_interior = interior[tets].any(axis=1)
    counts = [int(c) for c in field(out, "DegenerateTypeCounts")]
    figures = {
        "nodes": int(out.GetNumberOfPoints()), "tets": int(out.GetNumberOfCells()),
        "counts": dict(zip(component_names(out, "DegenerateTypeCounts"), counts)),
        "degenerate": int(sum(counts[2:6])), "inverted": counts[6],
        "degenerate_interior": int(np.count_nonzero((kind >= 1) & (kind <= 4) & with_interior)),
        "min_dihedral": field(out, "MinDihedralAngleStatistics")[0],
        "min_eas": field(out, "EASStatistics")[0],
        "mean_eas": field(out, "EASStatistics")[1],
        "quality_seconds": seconds}
    return out, figures


class SphereDuctLoop:
    """The loop's state: the current (remeshed) mesh, the original one, and for
    every current node its id in the original mesh (-1: created by remeshing)."""

    def __init__(self, size, steps, travel, cache_dir, deform_properties=None, remesh_properties=None, repeat=1,
                 centre_x=meshes.SPHERE_CENTRE[0], substeps=None):
        self.size, self.steps, self.repeat = size, steps, repeat
        self.shift = np.array([travel * DIAMETER / steps, 0.0, 0.0])
        self.start_centre = np.array([centre_x, meshes.SPHERE_CENTRE[1], meshes.SPHERE_CENTRE[2]], dtype=np.float64)
        self.centre = self.start_centre.copy()
        self.deform_properties = dict(RigidLayers=2) if deform_properties is None else deform_properties
        self.remesh_properties = {} if remesh_properties is None else remesh_properties
        # None: a step is Pseudo-Elastic Deform, then Local Remesh; k: Local Remesh alone with the
        # motion inside (DisplacementArray, Substeps k, 0 automatic)
        self.substeps = substeps
        points, tets = meshes.sphere_duct_mesh(size, centre_x, cache_dir)
        self.original = meshes.to_unstructured_grid(points, tets)
        self.original_points = points
        self.current = self.original
        self.root = np.arange(len(points))
        self.step = 0

    def displaced(self, grid, centre, shift):
        """A copy of grid with the prescribed Displacement for the sphere at centre
        (with Deform's WarmStart, the free nodes' values are the last step's
        MeshDisplacement, carried through Local Remesh: where CG starts)."""
        points, tets = meshes.grid_arrays(grid)
        displacement, sphere = meshes.sphere_displacement(points, tets, centre, shift)
        last = grid.GetPointData().GetArray("MeshDisplacement")
        if self.deform_properties.get("WarmStart") and last is not None:
            boundary = meshes.boundary_node_mask(tets, len(points))
            displacement[~boundary] = vtk_to_numpy(last)[~boundary]
        copy = vtkUnstructuredGrid()
        copy.ShallowCopy(grid)
        meshes.set_point_array(copy, "Displacement", displacement)
        return copy, sphere

    def deform(self, grid):
        source = producer(grid)
        moved = simple.PseudoElasticDeform(Input=source, DisplacementArray=["POINTS", "Displacement"],
                                           **self.deform_properties)
        out, seconds = run_filter(moved, self.repeat)
        delete(moved, source)
        return out, seconds

    def remesh(self, grid, **motion):
        source = producer(grid)
        repaired = simple.LocalRemesh(Input=source, **dict(self.remesh_properties, **motion))
        self.band = (repaired.SplitAbove, repaired.CollapseBelow)  # the size band in use
        if grid.GetPointData().GetArray("TargetSize") is not None:  # carried from the last step
            single = repaired.GetProperty("SizeArray").GetNumberOfElements() == 1
            repaired.SizeArray = "TargetSize" if single else ["POINTS", "TargetSize"]
        out, seconds = run_filter(repaired, self.repeat)
        delete(repaired, source)
        return out, seconds

    def advance(self, shift=None):
        """One step: deform the current mesh by the step's shift (self.shift
        unless given: a loop with a varying motion), then Local Remesh. Returns a
        dict with the grids (input with its Displacement, deformed (the input when
        the motion is Local Remesh's), remeshed) and the sphere-node mask of the input."""
        shift = self.shift if shift is None else np.asarray(shift, dtype=np.float64)
        self.step += 1
        start, sphere_before = self.displaced(self.current, self.centre, shift)
        if self.substeps is None:
            deformed, deform_seconds = self.deform(start)
            remeshed, remesh_seconds = self.remesh(deformed)
        else:
            remeshed, seconds = self.remesh(start, DisplacementArray="Displacement", Substeps=self.substeps,
                                            RigidLayers=self.deform_properties.get("RigidLayers", 2))
            deformed, deform_seconds = start, float(field(remeshed, "DeformSeconds", (0,))[0])
            remesh_seconds = seconds - deform_seconds
        original_id = vtk_to_numpy(remeshed.GetPointData().GetArray("OriginalPointId")).astype(np.int64)
        previous_root = self.root
        self.root = np.where(original_id >= 0, previous_root[np.maximum(original_id, 0)], -1)
        self.centre = self.centre + shift
        self.current = remeshed
        return dict(step=self.step, input=start, sphere=sphere_before, previous_root=previous_root,
                    deformed=deformed, remeshed=remeshed, deform_seconds=deform_seconds,
                    remesh_seconds=remesh_seconds)

    def check(self, result):
        """Check Mesh Invariants of Local Remesh's step (deformed -> remeshed;
        nodes may move where a repair needs it): (passed, [violations])."""
        before, after = producer(result["deformed"]), producer(result["remeshed"])
        checked = simple.CheckMeshInvariants(Input=before, Result=after, AllowMovedNodes=1)
        out, _ = run_filter(checked)
        delete(checked, after, before)
        violations = out.GetFieldData().GetAbstractArray("InvariantViolations")
        texts = [violations.GetValue(i) for i in range(violations.GetNumberOfValues())] if violations else []
        return bool(field(out, "InvariantsPassed", (0,))[0]), texts

    def without_remeshing(self, total=None):
        """The original mesh moved by the total shift so far (self.shift times
        the steps unless given), by Pseudo-Elastic Deform alone (same topology):
        (deformed grid, seconds)."""
        total = self.shift * self.step if total is None else total
        start, _ = self.displaced(self.original, self.start_centre, total)
        return self.deform(start)


def transfer_solution(source, target, repeat=1):
    """The other half of a global remesh: the solution (every point array of
    `source`, the mesh before) interpolated onto `target`, the new mesh, by
    vtkProbeFilter (a cell locator and barycentric weights). Returns the least
    seconds of `repeat` runs."""
    from vtkmodules.vtkFiltersCore import vtkProbeFilter
    best = float("inf")
    for _ in range(repeat):
        probe = vtkProbeFilter()
        probe.SetInputData(target)
        probe.SetSourceData(source)
        start = time.perf_counter()
        probe.Update()
        best = min(best, time.perf_counter() - start)
    return best


def gmsh_remesh(size, centre_x, folder, repeat=1, hxt=False):
    """The global alternative: gmsh meshes the whole domain with the sphere at
    centre_x (with `hxt`: its parallel HXT mesher on every core). Returns
    (grid, gmsh wall seconds: the least of `repeat` runs)."""
    msh = os.path.join(folder, "gmsh_%r%s.msh" % (float(centre_x), "_hxt" if hxt else ""))
    seconds = min(meshes.gmsh_sphere_duct(size, centre_x, msh, hxt=hxt) for _ in range(repeat))
    points, tets = meshes.read_msh2_tets(msh)
    os.unlink(msh)
    return meshes.to_unstructured_grid(points, tets), seconds


def remesh_figures(loop, result, quality_figures):
    """The per-step figures of the local remesh branch."""
    d, r = result["deformed"], result["remeshed"]
    changes = field(r, "NodeChanges", (0, 0, 0))
    sizes = field(r, "SizeChanges", (0, 0))
    figures = dict(quality_figures)
    figures.update({
        "deform_seconds": result["deform_seconds"], "remesh_seconds": result["remesh_seconds"],
        "deform_filter_seconds": field(d, "DeformSeconds", (float("nan"),))[0],
        "deform_iterations": field(d, "DeformIterations", (0,))[0],
        "deform_residual": field(d, "DeformResidual", (float("nan"),))[0],
        "deform_preconditioner": field(d, "DeformPreconditioner", (float("nan"),))[0],
        "deform_stage_seconds": field(d, "DeformStageSeconds"),
        "rigid_nodes": field(d, "RigidNodes", (0,))[0],
        "inverted_after_deform": field(d, "InvertedTets", (0,))[-1],  # (Before, After) the motion
        "stage_seconds": field(r, "StageSeconds"),
        "counts_before_remesh": field(r, "DegenerateTypeCountsBefore"),
        "moved": int(changes[0]), "created": int(changes[1]), "deleted": int(changes[2]),
        "splits": int(sizes[0]), "collapses": int(sizes[1]),
        "iterations": field(r, "LocalRemeshIterations", (0,))[0],
        "low_quality_interior_left": field(r, "LowQualityInterior", (float("nan"),) * 2)[1],
        "long_left": int(sizes[2]) if len(sizes) > 2 else 0, "short_left": int(sizes[3]) if len(sizes) > 3 else 0,
        "sphere_nodes": int(np.count_nonzero(result["sphere"])), "band": list(loop.band)})
    figures["touched"] = figures["moved"] + figures["created"] + figures["deleted"]
    return figures


def format_report(args, records):
    first = records[0]["remesh"]
    lines = ["Sphere in a square duct (Moyle & Ventikos Fig. 11): edge %g, %d steps of %.4g (%.3g diameters), "
             "sphere travel %.3g diameters" % (args.size, args.steps, records[-1]["shift_step"],
                                               records[-1]["shift_step"] / DIAMETER, args.travel),
             "start: %d nodes, %d tets; min dihedral %.2f deg, min EAS %.3f; Local Remesh's size band: split "
             "above %g, collapse below %g x the target edge length" % (
                 first["nodes"], first["tets"], first["min_dihedral"], first["min_eas"],
                 records[-1]["remesh"]["band"][0], records[-1]["remesh"]["band"][1]),
             "types: %s; 'interior' = with a node off the boundary" % " ".join(first["counts"]),
             ""]
    for rec in records[1:]:
        r, n, g = rec["remesh"], rec["noremesh"], rec.get("gmsh")
        c = lambda f: " ".join("%d" % n for n in f["counts"].values())
        lines += ["step %d: sphere centre x = %.4f (moved %.3g diameters)" % (rec["step"], rec["centre_x"],
                                                                             rec["travel"]),
                  "  local remesh: %d nodes (%.1f%% of start), %d tets; types %s; degenerate %d (interior %d), "
                  "inverted %d; min dihedral %.2f, min EAS %.3f" % (
                      r["nodes"], 100.0 * r["nodes"] / first["nodes"], r["tets"], c(r), r["degenerate"],
                      r["degenerate_interior"], r["inverted"], r["min_dihedral"], r["min_eas"]),
                  "    after deform, before remesh: types %s (inverted after deform %d, rigid nodes %d, "
                  "%d solver iterations)" % (
                      " ".join("%d" % v for v in (r["counts_before_remesh"] or ())), r["inverted_after_deform"],
                      r["rigid_nodes"], r["deform_iterations"]),
                  "    nodes moved / created / deleted: %d / %d / %d (%d touched, %.1f%%); splits %d, "
                  "collapses %d; %d iterations; low-quality interior tets left %s" % (
                      r["moved"], r["created"], r["deleted"], r["touched"], 100.0 * r["touched"] / r["nodes"],
                      r["splits"], r["collapses"], r["iterations"], r["low_quality_interior_left"]),
                  "    invariants of the Local Remesh step: %s" % r.get("invariants", "not checked"),
                  "    seconds: deform %.3f, local remesh %.3f (stages Reconnect/Remove/Size/Total: %s), "
                  "together %.3f" % (r["deform_seconds"], r["remesh_seconds"],
                                     " / ".join("%.3f" % v for v in (r["stage_seconds"] or ())),
                                     r["deform_seconds"] + r["remesh_seconds"]),
                  "  no remeshing: types %s; degenerate %d (interior %d), inverted %d; min dihedral %.2f, "
                  "min EAS %.3f; deform %.3f s" % (c(n), n["degenerate"], n["degenerate_interior"], n["inverted"],
                                                   n["min_dihedral"], n["min_eas"], n["deform_seconds"])]
        if g:
            lines.append("  gmsh global remesh: %d nodes, %d tets; types %s; degenerate %d, inverted %d; "
                         "min dihedral %.2f, min EAS %.3f; %.3f s (local / gmsh %.2f)" % (
                             g["nodes"], g["tets"], c(g), g["degenerate"], g["inverted"], g["min_dihedral"],
                             g["min_eas"], g["gmsh_seconds"],
                             (r["deform_seconds"] + r["remesh_seconds"]) / g["gmsh_seconds"]))
    last = records[-1]["remesh"]
    valid = all(rec["remesh"]["inverted"] == 0 and rec["remesh"]["degenerate_interior"] == 0 for rec in records[1:])
    counts_ok = all(abs(rec["remesh"]["nodes"] - first["nodes"]) <= 0.1 * first["nodes"] for rec in records[1:])
    lines += ["", "summary: every step valid (no inverted tet, no degenerate tet with an interior node): %s; "
              "node count within 10%% of the start: %s (%d -> %d)" % (
                  "yes" if valid else "NO", "yes" if counts_ok else "NO", first["nodes"], last["nodes"]),
              "invariants of every Local Remesh step: %s" % (
                  "not checked" if "invariants" not in last else
                  "all kept" if all(rec["remesh"]["invariants"] == "all kept" for rec in records[1:]) else "BROKEN"),
              "without remeshing at the last step: %d degenerate, %d inverted, min dihedral %.2f" % (
                  records[-1]["noremesh"]["degenerate"], records[-1]["noremesh"]["inverted"],
                  records[-1]["noremesh"]["min_dihedral"])]
    return lines


def plot(records, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    steps = [rec["step"] for rec in records]
    get = lambda branch, key: [rec[branch][key] if rec.get(branch) else np.nan for rec in records]
    has_gmsh = any(rec.get("gmsh") for rec in records)
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    for ax, key, title in [(axes[0, 0], "min_dihedral", "minimum dihedral angle (deg)"),
                           (axes[0, 1], "min_eas", "minimum EAS")]:
        ax.plot(steps, get("remesh", key), "o-", color=BLUE, label="Deform + Local Remesh")
        ax.plot(steps, get("noremesh", key), "s--", color=ORANGE, label="Deform only (no remeshing)")
        if has_gmsh:
            ax.plot(steps, get("gmsh", key), "^:", color=GREEN, label="gmsh global remesh")
        ax.set_title(title)
        ax.set_xlabel("step")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    ax = axes[1, 0]
    ax.plot(steps, get("remesh", "degenerate"), "o-", color=BLUE, label="Local Remesh: Type I-IV")
    ax.plot(steps, get("remesh", "inverted"), "x:", color=BLUE, label="Local Remesh: inverted")
    ax.plot(steps, get("noremesh", "degenerate"), "s--", color=ORANGE, label="no remeshing: Type I-IV")
    ax.plot(steps, get("noremesh", "inverted"), "x:", color=ORANGE, label="no remeshing: inverted")
    if has_gmsh:
        ax.plot(steps, get("gmsh", "degenerate"), "^:", color=GREEN, label="gmsh: Type I-IV")
    ax.set_title("degenerate (EAS < 0.2, Type I-IV) and inverted tets")
    ax.set_xlabel("step")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax = axes[1, 1]
    for key, style in [("moved", "o-"), ("created", "s-"), ("deleted", "^-")]:
        ax.plot(steps[1:], get("remesh", key)[1:], style, label="nodes " + key)
    ax2 = ax.twinx()
    nodes = np.array(get("remesh", "nodes"), dtype=float)
    ax2.plot(steps, 100.0 * nodes / nodes[0], "k--", label="node count, % of start")
    ax2.set_ylabel("node count, % of start")
    ax.set_title("nodes touched by Local Remesh per step")
    ax.set_xlabel("step")
    ax.grid(True, alpha=0.3)
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=8)
    fig.suptitle("Sphere in a duct (Fig. 11): quality per step")
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    plt.close(fig)


def view_for(title):
    view = simple.CreateRenderView()
    view.ViewSize = [1200, 700]
    view.OrientationAxesVisibility = 1
    view.Background = [1, 1, 1]
    view.UseColorPaletteForBackground = 0
    label = simple.Show(simple.Text(Text=title), view)
    label.Color = [0, 0, 0]
    label.WindowLocation = "Upper Left Corner"
    return view


def show_sphere(view, centre_x):
    sphere = simple.Sphere(Center=[centre_x, 1.0, 1.0], Radius=meshes.SPHERE_RADIUS * 0.995,
                           ThetaResolution=48, PhiResolution=24)
    shown = simple.Show(sphere, view)
    shown.DiffuseColor = [0.85, 0.75, 0.3]
    return sphere


def show_types(source, view, representation="Surface With Edges"):
    shown = simple.Show(source, view)
    shown.SetRepresentationType(representation)
    simple.ColorBy(shown, ("CELLS", "DegenerateType"))
    lut = simple.GetColorTransferFunction("DegenerateType")
    shown.SetScalarBarVisibility(view, True)
    bar = simple.GetScalarBar(lut, view)
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    return shown


def finish(view, png):
    simple.Render(view)
    view.CameraPosition = [2.0, -2.0, 6.0]
    view.CameraFocalPoint = [2.0, 1.0, 1.0]
    view.CameraViewUp = [0, 0.86, 0.51]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 1.55
    simple.SaveScreenshot(png, view, ImageResolution=[1200, 700])
    simple.Delete(view)


def pictures(noremesh, remeshed, centre_x, folder):
    """Fig. 11: (a) no remeshing, the mesh on the mid-plane z = 1 (whole cells,
    coloured by type); (b) its degenerate and inverted tets (below the
    mid-plane, so that the sphere shows); (c) with local remeshing: its
    mid-plane cells and degenerate tets (none)."""
    written = []
    sources = []

    def crinkle(source):
        cut = simple.Slice(Input=source, SliceType="Plane")
        cut.SliceType.Origin = [2.0, 1.0, 1.0]
        cut.SliceType.Normal = [0.0, 0.0, 1.0]
        cut.Crinkleslice = 1
        sources.append(cut)
        return cut

    def flat(source):
        cells = simple.Threshold(Input=source, Scalars=["CELLS", "DegenerateType"], LowerThreshold=1,
                                 UpperThreshold=5, ThresholdMethod="Between")
        cells.UpdatePipeline()
        sources.append(cells)
        return cells, cells.GetDataInformation().GetNumberOfCells()

    a, c = producer(noremesh), producer(remeshed)
    sources += [a, c]
    view = view_for("(a) no remeshing: the cells on the mid-plane, by type")
    show_types(crinkle(a), view)
    sources.append(show_sphere(view, centre_x))
    written.append(os.path.join(folder, "fig11_a_no_remeshing.png"))
    finish(view, written[-1])

    cells, count = flat(a)
    view = view_for("(b) no remeshing: %d degenerate / inverted tets (those below the mid-plane shown)" % count)
    hull = simple.Show(a, view)
    simple.ColorBy(hull, None)
    hull.DiffuseColor = [0.7, 0.7, 0.7]
    hull.Opacity = 0.1
    if count:
        lower = simple.Clip(Input=cells, ClipType="Plane")
        lower.ClipType.Origin = [2.0, 1.0, 1.0]
        lower.ClipType.Normal = [0.0, 0.0, 1.0]
        lower.Crinkleclip = 1
        lower.Invert = 1
        sources.append(lower)
        show_types(lower, view)
    sources.append(show_sphere(view, centre_x))
    written.append(os.path.join(folder, "fig11_b_degenerate_no_remeshing.png"))
    finish(view, written[-1])

    cells, count = flat(c)
    view = view_for("(c) with Local Remesh: mid-plane cells; degenerate / inverted tets: %s" %
                    (count if count else "none"))
    show_types(crinkle(c), view)
    if count:
        show_types(cells, view, "Surface")
    sources.append(show_sphere(view, centre_x))
    written.append(os.path.join(folder, "fig11_c_local_remesh.png"))
    finish(view, written[-1])
    for source in reversed(sources):
        simple.Delete(source)
    return written


def run(args):
    os.makedirs(args.output, exist_ok=True)
    load_plugin(args.plugin, NEEDS)
    cache = os.path.join(args.output, "gmsh")
    os.makedirs(cache, exist_ok=True)
    start_time = time.perf_counter()
    remesh_properties = {}
    if args.split_above:
        remesh_properties["SplitAbove"] = args.split_above
    if args.collapse_below:
        remesh_properties["CollapseBelow"] = args.collapse_below
    if args.max_iterations:
        remesh_properties["MaxIterations"] = args.max_iterations
    loop = SphereDuctLoop(args.size, args.steps, args.travel, cache,
                          dict(RigidLayers=args.rigid_layers, StiffeningExponent=args.stiffening,
                               WarmStart=int(args.warm_start), MotionReach=args.motion_reach), remesh_properties,
                          args.repeat)
    for branch in ("remesh", "noremesh"):
        os.makedirs(os.path.join(args.output, branch), exist_ok=True)
    measured, figures = quality(loop.original)
    records = [dict(step=0, centre_x=loop.centre[0], travel=0.0, shift_step=loop.shift[0],
                    remesh=dict(figures, moved=0, created=0, deleted=0, touched=0),
                    noremesh=dict(figures, deform_seconds=0.0))]
    pvd = {"remesh": [], "noremesh": []}
    if args.write_series:
        for branch in pvd:
            name = "%s/step_0000.vtu" % branch
            save_vtu(measured, os.path.join(args.output, name))
            pvd[branch].append((0, name))
    if not args.no_gmsh:
        g, seconds = gmsh_remesh(args.size, loop.centre[0], cache, args.repeat)
        records[0]["gmsh"] = dict(quality(g)[1], gmsh_seconds=seconds)
    print("step 0: %d nodes, %d tets, min dihedral %.2f" % (figures["nodes"], figures["tets"],
                                                           figures["min_dihedral"]), flush=True)
    for _ in range(args.steps):
        result = loop.advance()
        remeshed_q, qf = quality(result["remeshed"])
        rec = dict(step=loop.step, centre_x=loop.centre[0], travel=loop.step * loop.shift[0] / DIAMETER,
                   shift_step=loop.shift[0], remesh=remesh_figures(loop, result, qf))
        if args.check:
            passed, violations = loop.check(result)
            rec["remesh"]["invariants"] = "all kept" if passed else "; ".join(violations) or "FAILED"
        still, seconds = loop.without_remeshing()
        still_q, nf = quality(still)
        rec["noremesh"] = dict(nf, deform_seconds=seconds)
        if not args.no_gmsh:
            g, seconds = gmsh_remesh(args.size, loop.centre[0], cache, args.repeat)
            rec["gmsh"] = dict(quality(g)[1], gmsh_seconds=seconds)
            if args.hxt:
                h, seconds = gmsh_remesh(args.size, loop.centre[0], cache, args.repeat, hxt=True)
                rec["hxt"] = dict(quality(h)[1], gmsh_seconds=seconds,
                                  transfer_seconds=transfer_solution(result["deformed"], h, args.repeat))
        if args.write_series:
            for branch, grid in (("remesh", remeshed_q), ("noremesh", still_q)):
                name = "%s/step_%04d.vtu" % (branch, loop.step)
                save_vtu(grid, os.path.join(args.output, name))
                pvd[branch].append((loop.step, name))
        records.append(rec)
        r, n = rec["remesh"], rec["noremesh"]
        print("step %d: local remesh %d nodes, degenerate %d (interior %d), inverted %d, min dihedral %.2f, "
              "touched %d, %.2f s | no remeshing: degenerate %d, inverted %d, min dihedral %.2f%s" % (
                  rec["step"], r["nodes"], r["degenerate"], r["degenerate_interior"], r["inverted"],
                  r["min_dihedral"], r["touched"], r["deform_seconds"] + r["remesh_seconds"],
                  n["degenerate"], n["inverted"], n["min_dihedral"],
                  " | gmsh %.2f s, min dihedral %.2f" % (rec["gmsh"]["gmsh_seconds"], rec["gmsh"]["min_dihedral"])
                  if "gmsh" in rec else ""), flush=True)
    written = []
    if args.write_series:
        for branch in pvd:
            path = os.path.join(args.output, "%s.pvd" % branch)
            write_pvd(path, pvd[branch])
            written.append(path)
    report = format_report(args, records)
    report.append("wall time of the whole run (pictures excluded): %.1f s" % (time.perf_counter() - start_time))
    with open(os.path.join(args.output, "report.txt"), "w") as f:
        f.write("\n".join(report) + "\n")
    with open(os.path.join(args.output, "steps.json"), "w") as f:
        json.dump(records, f, indent=1, default=float)
    print("\n".join(report))
    png = os.path.join(args.output, "quality.png")
    plot(records, png)
    written += [os.path.join(args.output, "report.txt"), png]
    if not args.no_pictures:
        written += pictures(still_q, remeshed_q, loop.centre[0], args.output)
    print("wrote " + " ".join(written))
    return records


def parser():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--plugin", required=True, help="path of LocalRemesh.so")
    p.add_argument("--output", default="sphere_duct", help="folder for everything written")
    p.add_argument("--size", type=float, default=0.2, help="gmsh edge length (0.165: ~20k tets)")
    p.add_argument("--steps", type=int, default=8, help="number of steps")
    p.add_argument("--travel", type=float, default=2.4, help="total sphere travel, in sphere diameters")
    p.add_argument("--rigid-layers", type=int, default=2, help="Pseudo-Elastic Deform's RigidLayers")
    p.add_argument("--stiffening", type=float, default=0.0, help="Pseudo-Elastic Deform's StiffeningExponent")
    p.add_argument("--cold-start", dest="warm_start", action="store_false",
                   help="CG from zero; by default from the last step's MeshDisplacement (Deform's WarmStart)")
    p.add_argument("--motion-reach", type=float, default=0.0, help="Pseudo-Elastic Deform's MotionReach (0: whole domain)")
    # Local Remesh's size band (the filter's defaults unless given; bench/RESULTS-loop.md
    # has the node counts other bands give on this case).
    p.add_argument("--split-above", type=float, default=0.0,
                   help="Local Remesh's SplitAbove (0: the filter's default)")
    p.add_argument("--collapse-below", type=float, default=0.0,
                   help="Local Remesh's CollapseBelow (0: the filter's default)")
    p.add_argument("--max-iterations", type=int, default=0,
                   help="Local Remesh's MaxIterations (0: the filter's default)")
    p.add_argument("--check", action="store_true", help="Check Mesh Invariants on every Local Remesh step")
    p.add_argument("--repeat", type=int, default=1,
                   help="time each step's Deform, Local Remesh and gmsh remesh as the least of this many runs")
    p.add_argument("--no-gmsh", action="store_true", help="skip the global gmsh remesh beside each step")
    p.add_argument("--hxt", action="store_true",
                   help="beside it gmsh's parallel HXT mesher on every core, and the solution's transfer onto its "
                        "mesh (vtkProbeFilter)")
    p.add_argument("--no-pictures", action="store_true", help="no screenshots (no X server needed)")
    p.add_argument("--no-series", dest="write_series", action="store_false", help="do not write the .pvd series")
    return p


if __name__ == "__main__":
    run(parser().parse_args())
