"""The stages demo: the bundled sheared cube (the paper's §3.2 test mesh,
z' = z + 1.5 y) through Compute EE/NE Quality, Reconnect (DP Flips), Remove
Degenerate Tets and Compute EE/NE Quality again, each result checked by Check
Mesh Invariants, with a text report and pictures of the flat tets, coloured by
type: input, after reconnection, after removal.
The stages one by one (`make demo` runs Examples/demo.py, the moving sphere);
also a template for scripts:

    xvfb-run -a pvpython Examples/stages_demo.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so
"""
import argparse
import os
import sys

from paraview import servermanager
from paraview import simple

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
from localremesh_tools.pipeline import load_plugin  # noqa: E402
TYPES = ["Not a tet", "Fine", "Type I", "Type II", "Type III", "Type IV", "Inverted"]
MEASURES = ["SF", "NSR", "QSNormalized", "EAS", "MinDihedralAngle", "MaxDihedralAngle",
            "EE", "NE", "SE", "NF"]


def quality_report(before, after):
    """Counts per type and min/mean/max of every measure, before and after."""
    fb, fa = before.GetFieldData(), after.GetFieldData()
    lines = ["thresholds (SE, NE, EAS, EE): %s" % (fb.GetArray("ClassificationThresholds").GetTuple(0),),
             "", "%-10s %10s %10s" % ("type", "before", "after")]
    counts = zip(fb.GetArray("DegenerateTypeCounts").GetTuple(0), fa.GetArray("DegenerateTypeCounts").GetTuple(0))
    lines += ["%-10s %10d %10d" % (name, b, a) for name, (b, a) in zip(TYPES, counts)]
    lines += ["", "%-18s %32s   %32s" % ("measure", "before: min / mean / max", "after: min / mean / max")]
    for name in MEASURES:
        b = fb.GetArray(name + "Statistics").GetTuple(0)
        a = fa.GetArray(name + "Statistics").GetTuple(0)
        lines.append("%-18s %10.4g %10.4g %10.4g   %10.4g %10.4g %10.4g" % (name, b[0], b[1], b[2], a[0], a[1], a[2]))
    return lines


def reconnect_report(reconnected, check):
    fd, fc = reconnected.GetFieldData(), check.GetFieldData()
    tuples = lambda a: [a.GetTuple(i)[0] for i in range(a.GetNumberOfTuples())]
    sweep = tuples(fd.GetArray("SweepThresholds"))
    below = zip(tuples(fd.GetArray("TetsBelowThresholdBefore")), tuples(fd.GetArray("TetsBelowThresholdAfter")),
                tuples(fd.GetArray("PercentRemovedBelowThreshold")))
    edges = tuples(fd.GetArray("EdgeRemovalsByRingSize"))
    faces = tuples(fd.GetArray("FaceRemovalsByFaceCount"))
    violations = fc.GetAbstractArray("InvariantViolations")
    lines = ["", "Reconnect (DP Flips): %.2f s" % fd.GetArray("ReconnectSeconds").GetValue(0),
             "tets below EAS threshold (before -> after, removed):"]
    lines += ["  EAS < %.1f: %6d -> %6d  (%.0f%%)" % (t, b, a, p) for t, (b, a, p) in zip(sweep, below)]
    lines += ["edge removals by ring size: " + ", ".join("%d: %d" % (m, n) for m, n in enumerate(edges) if n),
              "multi-face removals by faces: " + ", ".join("%d: %d" % (k, n) for k, n in enumerate(faces) if n),
              "nodes moved / created / deleted: %d / %d / %d" % fc.GetArray("NodeChanges").GetTuple(0)[1:],
              "invariants: %s" % ("all kept" if fc.GetArray("InvariantsPassed").GetValue(0) else
                                  "; ".join(violations.GetValue(i) for i in range(violations.GetNumberOfValues())))]
    return lines


def removal_report(removed, check):
    fd, fc = removed.GetFieldData(), check.GetFieldData()
    tuples = lambda name: [int(fd.GetArray(name).GetTuple(i)[0]) for i in range(fd.GetArray(name).GetNumberOfTuples())]
    found, repaired, left = tuples("DegenerateFound"), tuples("DegenerateRepaired"), tuples("DegenerateLeft")
    violations = fc.GetAbstractArray("InvariantViolations")
    lines = ["", "Remove Degenerate Tets: %.2f s, %d passes" % (
        fd.GetArray("RemoveSeconds").GetValue(0), fd.GetArray("RemovalPasses").GetTuple(0)[0]),
        "             Type I  Type II  Type III  Type IV"]
    for name, values in [("found", found), ("repaired", repaired), ("left", left)]:
        lines.append("%-10s %8d %8d %9d %8d" % ((name,) + tuple(values)))
    for name in ["LeftNoRepairApplies", "LeftLocked", "LeftNotConforming", "LeftWouldInvert", "LeftWouldLowerQuality",
                 "LeftBoundedBySurface"]:
        values = tuples(name)
        if any(values):
            lines.append("  %-24s %s" % (name[4:], values))
    lines += ["repairs by method (I-IV, node moved, node inserted): %s" % tuples("RepairsByMethod"),
              "nodes moved / created / deleted: %d / %d / %d (largest move %.3g)" % (
                  fc.GetArray("NodeChanges").GetTuple(0)[1:] + (fd.GetArray("LargestNodeDisplacement").GetValue(0),)),
              "invariants: %s" % ("all kept" if fc.GetArray("InvariantsPassed").GetValue(0) else
                                  "; ".join(violations.GetValue(i) for i in range(violations.GetNumberOfValues())))]
    return lines


REPAIR_NAMES = ["Type I's repair", "Type II's repair", "Type III's / a collapse", "Type IV's repair",
                "a node moved", "a node inserted"]


def picture(quality, png, title, array="DegenerateType", last=5):
    """The mesh as a faint hull and its cells with `array` in 1..last solid
    (none: the title says so)."""
    view = simple.CreateRenderView()
    view.ViewSize = [1200, 900]
    view.OrientationAxesVisibility = 1
    view.Background = [1, 1, 1]
    view.UseColorPaletteForBackground = 0
    hull = simple.Show(quality, view)
    hull.SetRepresentationType("Surface")
    simple.ColorBy(hull, None)
    hull.DiffuseColor = [0.7, 0.7, 0.7]
    hull.Opacity = 0.12
    flat = simple.Threshold(Input=quality, Scalars=["CELLS", array],
                            LowerThreshold=1, UpperThreshold=last, ThresholdMethod="Between")
    flat.UpdatePipeline()
    if flat.GetDataInformation().GetNumberOfCells() == 0:
        title += ": none"
    else:
        shown = simple.Show(flat, view)
        shown.SetRepresentationType("Surface With Edges")
        simple.ColorBy(shown, ("CELLS", array))
        lut = simple.GetColorTransferFunction(array)
        if array == "RepairType":  # categories, like DegenerateType's (the plugin names those)
            lut.InterpretValuesAsCategories = 1
            lut.Annotations = sum(([str(k + 1), name] for k, name in enumerate(REPAIR_NAMES)), [])
            lut.IndexedColors = [0.12, 0.47, 0.71, 1.0, 0.5, 0.05, 0.17, 0.63, 0.17, 0.58, 0.4, 0.74,
                                 0.55, 0.34, 0.29, 0.89, 0.47, 0.76]
        shown.SetScalarBarVisibility(view, True)
        bar = simple.GetScalarBar(lut, view)
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
    label = simple.Show(simple.Text(Text=title), view)
    label.Color = [0, 0, 0]
    label.WindowLocation = "Upper Left Corner"
    simple.Render(view)  # the first render resets the camera; set ours after it
    view.CameraPosition = [4.0, -3.0, 2.2]
    view.CameraFocalPoint = [0.5, 0.5, 1.25]
    view.CameraViewUp = [0, 0, 1]
    simple.ResetCamera(view)
    simple.SaveScreenshot(png, view, ImageResolution=[1200, 900])


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True, help="path of LocalRemesh.so")
    parser.add_argument("--mesh", default=os.path.join(HERE, "Data", "sheared_cube.vtu"))
    parser.add_argument("--output", default="demo", help="folder for the report, pictures and mesh")
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)

    load_plugin(args.plugin)
    mesh = simple.XMLUnstructuredGridReader(FileName=[args.mesh])
    before = simple.ComputeEENEQuality(Input=mesh)
    reconnected = simple.ReconnectDPFlips(Input=mesh)
    after = simple.ComputeEENEQuality(Input=reconnected)
    check = simple.CheckMeshInvariants(Input=mesh, Result=reconnected)
    removed = simple.RemoveDegenerateTets(Input=reconnected)
    final = simple.ComputeEENEQuality(Input=removed)
    check_removed = simple.CheckMeshInvariants(Input=mesh, Result=removed, AllowMovedNodes=1)
    data = {name: servermanager.Fetch(proxy) for name, proxy in
            [("before", before), ("reconnected", reconnected), ("after", after), ("check", check),
             ("removed", removed), ("final", final), ("check_removed", check_removed)]}
    lines = ["LocalRemesh demo: %s (%d points, %d tets)" % (args.mesh, data["before"].GetNumberOfPoints(),
                                                            data["before"].GetNumberOfCells()), ""]
    lines += ["after Reconnect:"] + quality_report(data["before"], data["after"])
    lines += reconnect_report(data["reconnected"], data["check"])
    lines += ["", "after Reconnect and Remove Degenerate Tets:"] + quality_report(data["before"], data["final"])
    lines += removal_report(data["removed"], data["check_removed"])
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.output, "report.txt"), "w") as f:
        f.write(text)
    print(text)
    simple.SaveData(os.path.join(args.output, "sheared_cube_reconnected.vtu"), proxy=after,
                    DataMode="Binary")
    simple.SaveData(os.path.join(args.output, "sheared_cube_repaired.vtu"), proxy=final, DataMode="Binary")
    for name, proxy, title in [("before", before, "input: flat tets by type"),
                               ("after", after, "after Reconnect (DP Flips): flat tets by type"),
                               ("final", final, "after Reconnect and Remove Degenerate Tets: flat tets left")]:
        picture(proxy, os.path.join(args.output, "quality_%s.png" % name), title)
    picture(final, os.path.join(args.output, "repairs.png"),
            "Remove Degenerate Tets: the cells its repairs made", "RepairType", len(REPAIR_NAMES))
    print("wrote", os.path.join(args.output, "report.txt"), os.path.join(args.output, "quality_final.png"),
          os.path.join(args.output, "repairs.png"))


if __name__ == "__main__":
    main()
