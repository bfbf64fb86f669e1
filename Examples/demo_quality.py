"""The demo: Compute EE/NE Quality on the bundled sheared cube (the paper's
§3.2 test mesh, z' = z + 1.5 y), with a text report and a picture of the flat
tets coloured by type. Run by `make demo`; also a template for scripts:

    pvpython Examples/demo_quality.py --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so
"""
import argparse
import os

from paraview import servermanager
from paraview import simple

HERE = os.path.dirname(os.path.abspath(__file__))
TYPES = ["Not a tet", "Fine", "Type I", "Type II", "Type III", "Type IV", "Inverted"]
MEASURES = ["SF", "NSR", "QSNormalized", "EAS", "MinDihedralAngle", "MaxDihedralAngle",
            "EE", "NE", "SE", "NF"]


def report(data, mesh_path):
    fd = data.GetFieldData()
    counts = fd.GetArray("DegenerateTypeCounts").GetTuple(0)
    lines = ["LocalRemesh - Compute EE/NE Quality",
             "mesh: %s (%d points, %d cells)" % (mesh_path, data.GetNumberOfPoints(),
                                                  data.GetNumberOfCells()),
             "thresholds (SE, NE, EAS, EE): %s" % (fd.GetArray("ClassificationThresholds").GetTuple(0),),
             "", "DegenerateType counts:"]
    lines += ["  %-10s %8d" % (name, count) for name, count in zip(TYPES, counts)]
    lines += ["", "%-18s %12s %12s %12s" % ("measure", "min", "mean", "max")]
    for name in MEASURES:
        low, mean, high, _ = fd.GetArray(name + "Statistics").GetTuple(0)
        lines.append("%-18s %12.6g %12.6g %12.6g" % (name, low, mean, high))
    return "\n".join(lines) + "\n"


def picture(quality, png):
    view = simple.CreateRenderView()
    view.ViewSize = [1200, 900]
    view.OrientationAxesVisibility = 1
    view.Background = [1, 1, 1]
    view.UseColorPaletteForBackground = 0
    # the whole mesh as a faint hull, the flat tets solid and coloured by type
    hull = simple.Show(quality, view)
    hull.SetRepresentationType("Surface")
    simple.ColorBy(hull, None)
    hull.DiffuseColor = [0.7, 0.7, 0.7]
    hull.Opacity = 0.12
    flat = simple.Threshold(Input=quality, Scalars=["CELLS", "DegenerateType"],
                            LowerThreshold=1, UpperThreshold=5, ThresholdMethod="Between")
    shown = simple.Show(flat, view)
    shown.SetRepresentationType("Surface With Edges")
    simple.ColorBy(shown, ("CELLS", "DegenerateType"))
    shown.SetScalarBarVisibility(view, True)
    bar = simple.GetScalarBar(simple.GetColorTransferFunction("DegenerateType"), view)
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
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
    parser.add_argument("--output", default="demo", help="folder for the report, picture and mesh")
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)

    simple.LoadPlugin(args.plugin, remote=False, ns=vars(simple))
    mesh = simple.XMLUnstructuredGridReader(FileName=[args.mesh])
    quality = simple.ComputeEENEQuality(Input=mesh)
    quality.UpdatePipeline()
    text = report(servermanager.Fetch(quality), args.mesh)
    with open(os.path.join(args.output, "quality_report.txt"), "w") as f:
        f.write(text)
    print(text)
    simple.SaveData(os.path.join(args.output, "sheared_cube_quality.vtu"), proxy=quality,
                    DataMode="Binary")
    png = os.path.join(args.output, "quality.png")
    picture(quality, png)
    print("wrote", os.path.join(args.output, "quality_report.txt"), png)


if __name__ == "__main__":
    main()
