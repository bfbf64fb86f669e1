"""Test and example meshes, generated with gmsh at run time (no committed data
of unclear origin), and the paper's deformations (§3.2).

Usable from pvpython/pvbatch (it imports VTK from ParaView) and as a script:
    pvpython Examples/meshes.py --size 0.1 --deform shear -o sheared.vtu
"""
import argparse
import os
import subprocess
import tempfile

import numpy as np

CUBE_GEO = """
lc = {size};
Point(1) = {{0, 0, 0, lc}};
l[] = Extrude {{1, 0, 0}} {{ Point{{1}}; }};
s[] = Extrude {{0, 1, 0}} {{ Line{{l[1]}}; }};
v[] = Extrude {{0, 0, 1}} {{ Surface{{s[1]}}; }};
Physical Volume(1) = {{v[1]}};
"""


def gmsh_cube(size, msh_path):
    """Unit cube tet mesh with target edge `size`; deterministic (one thread)."""
    with tempfile.NamedTemporaryFile("w", suffix=".geo", delete=False) as geo:
        geo.write(CUBE_GEO.format(size=size))
    try:
        subprocess.run(["gmsh", "-3", "-nt", "1", "-format", "msh2", "-v", "1",
                        "-o", msh_path, geo.name], check=True, stdout=subprocess.DEVNULL)
    finally:
        os.unlink(geo.name)


def read_msh2_tets(msh_path):
    """Nodes and linear tets (type 4) of an ASCII gmsh 2.2 file."""
    with open(msh_path) as f:
        lines = f.read().split("\n")
    i = lines.index("$Nodes")
    n = int(lines[i + 1])
    nodes = np.array([l.split() for l in lines[i + 2:i + 2 + n]], dtype=float)
    ids = nodes[:, 0].astype(np.int64)
    index = np.full(ids.max() + 1, -1, dtype=np.int64)
    index[ids] = np.arange(n)
    j = lines.index("$Elements")
    m = int(lines[j + 1])
    tets = []
    for line in lines[j + 2:j + 2 + m]:
        fields = line.split()
        if fields[1] == "4":
            ntags = int(fields[2])
            tets.append(fields[3 + ntags:7 + ntags])
    tets = index[np.array(tets, dtype=np.int64)]
    return nodes[:, 1:4].copy(), tets


def deform(points, kind):
    """The distortions of §3.2 (z' = 3z, z' = z/3) and the volume-preserving
    form of its shear (z' = z + 1.5 y; the printed z' = 1.5 y flattens the mesh)."""
    p = points.copy()
    if kind == "stretch":
        p[:, 2] *= 3.0
    elif kind == "compress":
        p[:, 2] /= 3.0
    elif kind == "shear":
        p[:, 2] += 1.5 * p[:, 1]
    elif kind != "none":
        raise ValueError("unknown deformation " + kind)
    return p


def to_unstructured_grid(points, tets):
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid

    grid = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    grid.SetPoints(pts)
    cells = vtkCellArray()
    offsets = np.arange(0, 4 * len(tets) + 1, 4, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(tets, dtype=np.int64).ravel(), deep=True))
    grid.SetCells(VTK_TETRA, cells)
    return grid


def write_vtu(grid, path):
    # Inline base64, not appended raw data: ParaView 5.11's reader fails on the
    # latter with Debian's expat (see SETUP.md).
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    writer.SetDataModeToBinary()
    writer.Write()


def cube_mesh(size, deformation="none", cache_dir=None):
    """(points, tets) of the deformed unit cube, cached as .msh in cache_dir."""
    cache_dir = cache_dir or tempfile.gettempdir()
    os.makedirs(cache_dir, exist_ok=True)
    msh = os.path.join(cache_dir, "cube_%g.msh" % size)
    if not os.path.exists(msh):
        gmsh_cube(size, msh + ".part")
        os.replace(msh + ".part", msh)
    points, tets = read_msh2_tets(msh)
    return deform(points, deformation), tets


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--size", type=float, default=0.1, help="target edge length")
    parser.add_argument("--deform", default="none", choices=["none", "stretch", "compress", "shear"])
    parser.add_argument("-o", "--output", required=True, help=".vtu file to write")
    args = parser.parse_args()
    points, tets = cube_mesh(args.size, args.deform, os.path.dirname(os.path.abspath(args.output)))
    write_vtu(to_unstructured_grid(points, tets), args.output)
    print("%s: %d nodes, %d tets" % (args.output, len(points), len(tets)))


if __name__ == "__main__":
    main()
