"""Reproduces the paper's Fig. 1: isosurfaces of SF, NSR, QS, EAS, EE and NE
for a tet with the fixed equilateral base (0,0,0), (2,0,0), (1,sqrt3,0) and
its apex swept over a grid above it. Every grid point is one tet of an
unstructured grid run through Compute EE/NE Quality; the cell values become
point values of an image, and ParaView contours them.

    xvfb-run -a pvpython Examples/fig1_isosurfaces.py --plugin .../LocalRemesh.so --output fig1
"""
import argparse
import math
import os

import sys

import numpy as np
from paraview import simple
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData, vtkCellArray
from vtkmodules.vtkCommonCore import vtkPoints

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from localremesh_tools import meshes  # noqa: E402
from localremesh_tools.pipeline import fetch, load_plugin, producer  # noqa: E402

BASE = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [1.0, math.sqrt(3.0), 0.0]])
# (measure, isovalues): the paper's measures; EE and NE relative to the mean edge
PANELS = [("SF", [0.2, 0.4, 0.6, 0.8]), ("NSR", [0.2, 0.4, 0.6, 0.8]),
          ("QS", None), ("EAS", [0.2, 0.4, 0.6, 0.8]),
          ("EE", [0.1, 0.2, 0.3, 0.4]), ("NE", [0.1, 0.2, 0.3, 0.4])]


def apex_grid(n):
    origin = np.array([-1.0, -1.2, 0.02])
    extent = np.array([4.0, 4.2, 2.6])
    spacing = extent / (np.array(n) - 1)
    axes = [origin[i] + spacing[i] * np.arange(n[i]) for i in range(3)]
    z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")  # x fastest, as vtkImageData
    return origin, spacing, np.column_stack([x.ravel(), y.ravel(), z.ravel()])


def base_triangle():
    pts = vtkPoints()
    for p in BASE:
        pts.InsertNextPoint(p)
    cells = vtkCellArray()
    cells.InsertNextCell(3, [0, 1, 2])
    poly = vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(cells)
    return poly


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--output", default="fig1")
    parser.add_argument("--resolution", type=int, default=48)
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    load_plugin(args.plugin)

    n = (args.resolution, args.resolution, int(args.resolution * 0.65))
    origin, spacing, apexes = apex_grid(n)
    points = np.vstack([BASE, apexes])
    tets = np.column_stack([np.zeros(len(apexes)), np.ones(len(apexes)), np.full(len(apexes), 2),
                            3 + np.arange(len(apexes))]).astype(np.int64)
    quality = simple.ComputeEENEQuality(Input=producer(meshes.to_unstructured_grid(points, tets)))
    data = fetch(quality)

    image = vtkImageData()
    image.SetDimensions(*n)
    image.SetOrigin(*origin)
    image.SetSpacing(*spacing)
    for name, _ in PANELS:
        values = vtk_to_numpy(data.GetCellData().GetArray(name)).copy()
        array = numpy_to_vtk(values, deep=True)
        array.SetName(name)
        image.GetPointData().AddArray(array)
    grid = producer(image)
    base = producer(base_triangle())

    pngs = []
    for index, (name, levels) in enumerate(PANELS):
        values = image.GetPointData().GetArray(name)
        if levels is None:  # QS is dimensional: levels at fractions of its maximum
            top = values.GetRange()[1]
            levels = [top * f for f in (0.2, 0.4, 0.6, 0.8)]
        view = simple.CreateRenderView()
        view.ViewSize = [600, 500]
        view.Background = [1, 1, 1]
        view.UseColorPaletteForBackground = 0
        view.OrientationAxesVisibility = 0
        contour = simple.Contour(Input=grid, ContourBy=["POINTS", name], Isosurfaces=levels,
                                 ComputeScalars=1)
        shown = simple.Show(contour, view)
        simple.ColorBy(shown, ("POINTS", name))
        lut = simple.GetColorTransferFunction(name + "_fig1")
        lut.ApplyPreset("Cool to Warm", True)
        lut.RescaleTransferFunction(min(levels), max(levels))
        shown.LookupTable = lut
        shown.Opacity = 0.45
        tri = simple.Show(base, view)
        tri.DiffuseColor = [0.1, 0.1, 0.1]
        text = simple.Text(Text="(%s) %s" % ("abcdef"[index], name))
        label = simple.Show(text, view)
        label.Color = [0, 0, 0]
        label.WindowLocation = "Upper Left Corner"
        simple.Render(view)
        view.CameraPosition = [6.5, -6.0, 5.0]
        view.CameraFocalPoint = [1.0, 0.6, 0.9]
        view.CameraViewUp = [0, 0, 1]
        simple.ResetCamera(view)
        png = os.path.join(args.output, "fig1_%s.png" % name)
        simple.SaveScreenshot(png, view, ImageResolution=[600, 500])
        pngs.append(png)

    # one montage, 3 x 2, like the paper's figure
    from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
    from vtkmodules.vtkFiltersCore import vtkImageAppend
    rows = []
    for r in range(2):
        row = vtkImageAppend()
        row.SetAppendAxis(0)
        for png in pngs[3 * (1 - r):3 * (1 - r) + 3]:  # image y runs upwards
            reader = vtkPNGReader()
            reader.SetFileName(png)
            row.AddInputConnection(reader.GetOutputPort())
        rows.append(row)
    grid_image = vtkImageAppend()
    grid_image.SetAppendAxis(1)
    for row in rows:
        grid_image.AddInputConnection(row.GetOutputPort())
    writer = vtkPNGWriter()
    writer.SetFileName(os.path.join(args.output, "fig1_isosurfaces.png"))
    writer.SetInputConnection(grid_image.GetOutputPort())
    writer.Write()
    print("wrote", os.path.join(args.output, "fig1_isosurfaces.png"))


if __name__ == "__main__":
    main()
