"""What every module of the batch command shares: the filters it runs, the arrays
it adds, the formats, the one-line error."""
import re

# The filters this command runs, by role: (pvpython name, option prefix). The whole
# command-line interface of each is built from the loaded proxy, so switching a filter
# is this one table.
STAGES = {
    "deform": ("PseudoElasticDeform", "deform-"),
    "remesh": ("LocalRemesh", ""),
}
# Properties set by one option for every stage that has them, and properties set by
# another option of this command.
SHARED = {"RegionArray": "region-array"}
SET_BY = {("deform", "DisplacementArray"): "--deform ARRAY"}
# Cell arrays used as RegionArray when the input has them (region ids of solver formats).
REGION_ARRAYS = ["gmsh:physical", "medit:ref"]
# ParaView-side formats: written back by VTK's own writers.
VTK_FORMATS = {".vtu": "vtu", ".pvtu": "pvtu", ".vtk": "vtk"}
# A cell array this command adds to meshio input to map output cells to their input cell
# (new cells inherit their parent's cell data); removed before writing.
PARENT = "localremesh:InputCell"
# A cell array this command adds to meshio input with cell sets (Abaqus *ELSET, ...) but
# no region ids: one value per combination of sets, the default RegionArray; removed too.
SET_REGION = "localremesh:CellSetRegion"
INTERNAL = (PARENT, SET_REGION)
# Formats written as one file (first to a temporary file beside OUT, then renamed).
SINGLE_FILE = {"vtu", "vtk", "gmsh", "gmsh22", "medit", "abaqus", "ansys", "nastran", "avsucd", "su2", "ugrid"}


class Failure(Exception):
    """A one-line error for the user."""


def one_line(text):
    return " ".join((text or "").split())


def kebab(name):
    """MaxRingSize -> max-ring-size, SEThreshold -> se-threshold, TypeIBreakPoint -> type-i-break-point."""
    s = re.sub(r"([a-z0-9])([A-Z])", r"\1-\2", name)
    s = re.sub(r"([A-Z]+)([A-Z][a-z])", r"\1-\2", s)
    return s.lower()


def count_tets(grid):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    if grid.GetNumberOfCells() == 0:
        return 0
    return int(np.count_nonzero(vtk_to_numpy(grid.GetCellTypesArray()) == 10))


def counts(grid):
    """(tets, nodes, other cells) of a grid."""
    tets = count_tets(grid)
    return tets, grid.GetNumberOfPoints(), grid.GetNumberOfCells() - tets
