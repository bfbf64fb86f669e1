"""LocalRemesh for Python: the five stages of the ParaView plugin on numpy arrays.

    import localremesh
    mesh = localremesh.Mesh(points, tets)                 # (n, 3) floats, (m, 4) point ids
    out = localremesh.local_remesh(mesh, max_iterations=3)
    out.points, out.tets, out.point_data, out.cell_data, out.summary

The stages are the filters' (the same core, options, defaults, output arrays and
summary, bit for bit): quality (Compute EE/NE Quality), reconnect (Reconnect (DP
Flips)), remove_degenerate (Remove Degenerate Tets), pseudo_elastic_deform
(Pseudo-Elastic Deform) and local_remesh (Local Remesh). Their keyword options are
the filters' property names in snake_case (SEThreshold: se_threshold), with the
core's defaults; None for any option means its default. localremesh.options(stage)
lists them. Bad input raises InputError (a ValueError) with the filter's words.

numpy is imported when first needed, not with the package (the command
`localremesh --help` starts without it).
"""
import inspect as _inspect

from . import _core
from ._core import InputError

__all__ = ["Mesh", "InputError", "quality", "reconnect", "remove_degenerate", "pseudo_elastic_deform",
           "local_remesh", "check_invariants", "options", "from_meshio", "to_meshio", "from_pyvista", "to_pyvista"]

InputError.__module__ = __name__
InputError.__doc__ = "Bad input to a stage, with the words of the ParaView filter's error (a ValueError)."

def _np():
    import numpy
    return numpy


class Mesh:
    """A tetrahedral mesh: points (n, 3) float64, tets (m, 4) int64 point ids (positive
    orientation, as VTK's), point_data and cell_data (dicts: name -> array with one
    tuple per point or tet, shape (n,) or (n, k)), regions (None, or one integer per
    tet: the interfaces between regions never change) and summary (what the stage
    that made it reports: name -> {component: value}, the filters' field data).

    Integer (and bool) arrays are integral: a new node's value is rounded; the
    stages give them back as int64, and float arrays as float64. The cell array
    SweepMemory (uint64) is the reconnection sweep's memory between runs."""

    def __init__(self, points, tets, point_data=None, cell_data=None, regions=None):
        np = _np()
        points = np.asarray(points)
        if points.ndim != 2 or points.shape[1] != 3 or (points.size and points.dtype.kind not in "fiu"):
            raise InputError("points must be an (n, 3) array of coordinates, not %s %s" % (
                _shape(points), points.dtype))
        tets = np.asarray(tets)
        if tets.ndim != 2 or tets.shape[1] != 4 or (tets.size and tets.dtype.kind not in "iu"):
            raise InputError("tets must be an (m, 4) array of integer point ids, not %s %s" % (
                _shape(tets), tets.dtype))
        self.points = np.ascontiguousarray(points, dtype=np.float64)
        self.tets = np.ascontiguousarray(tets, dtype=np.int64)
        self.point_data = _arrays(point_data, len(self.points), "point")
        self.cell_data = _arrays(cell_data, len(self.tets), "cell")
        if regions is not None:
            regions = np.asarray(regions)
            if regions.shape != (len(self.tets),) or (regions.size and regions.dtype.kind not in "iub"):
                raise InputError("regions must be one integer per tet (%d), not %s %s" % (
                    len(self.tets), _shape(regions), regions.dtype))
            regions = np.ascontiguousarray(regions, dtype=np.int64)
        self.regions = regions
        self.summary = {}

    def __repr__(self):
        return "<localremesh.Mesh: %d points, %d tets, point data %s, cell data %s>" % (
            len(self.points), len(self.tets), sorted(self.point_data), sorted(self.cell_data))

    def copy(self):
        """A deep copy."""
        out = Mesh.__new__(Mesh)
        out.points, out.tets = self.points.copy(), self.tets.copy()
        out.point_data = {k: v.copy() for k, v in self.point_data.items()}
        out.cell_data = {k: v.copy() for k, v in self.cell_data.items()}
        out.regions = None if self.regions is None else self.regions.copy()
        out.summary = {k: dict(v) for k, v in self.summary.items()}
        return out


def _shape(array):
    return "shape %s" % (array.shape,)


def _arrays(data, tuples, where):
    np = _np()
    out = {}
    for name, values in (data or {}).items():
        if not isinstance(name, str):
            raise InputError("%s array names must be str, not %r" % (where, name))
        values = np.asarray(values)
        if values.ndim < 1 or values.shape[0] != tuples:
            raise InputError("%s array '%s' has %s for %d %s" % (
                where, name, "%d tuples" % values.shape[0] if values.ndim else "no tuples", tuples,
                "points" if where == "point" else "tets"))
        if values.dtype.kind not in "fiub":
            raise InputError("%s array '%s' holds %s, not numbers" % (where, name, values.dtype))
        out[name] = values
    return out


def _from_core(result):
    points, tets, regions, point_data, cell_data, summary = result
    out = Mesh.__new__(Mesh)
    out.points, out.tets, out.regions = points, tets, regions
    out.point_data, out.cell_data, out.summary = point_data, cell_data, summary
    return out


def _run(stage, mesh, options):
    if not isinstance(mesh, Mesh):
        raise TypeError("%s() takes a localremesh.Mesh, not %s" % (stage, type(mesh).__name__))
    # (the option table and its checks are the module's; None: the default)
    return _from_core(_core.run(stage, mesh.points, mesh.tets, mesh.regions, mesh.point_data, mesh.cell_data,
                                options))


def options(stage):
    """{keyword: (default, filter property, description)} of a stage ("quality",
    "reconnect", "remove_degenerate", "pseudo_elastic_deform", "local_remesh"); the
    defaults are the core's option structs', as the filters' are."""
    return {k: (default, prop, doc) for k, (default, prop, doc, _) in _core.options(stage).items()}


class QualityArrays(dict):
    """quality()'s per-tet arrays (name -> array), with the stage's summary in .summary."""
    summary = {}


def quality(mesh, **thresholds):
    """Compute EE/NE Quality: a dict of per-tet arrays (each measure, DegenerateType,
    NFReal, EECrossing; .summary: the type counts, each measure's statistics, the
    thresholds)."""
    if not isinstance(mesh, Mesh):
        raise TypeError("quality() takes a localremesh.Mesh, not %s" % type(mesh).__name__)
    rated = _from_core(_core.run("quality", mesh.points, mesh.tets, None, {}, {}, thresholds))
    out = QualityArrays(rated.cell_data)
    out.summary = rated.summary
    return out


def reconnect(mesh, **options):
    """Reconnect (DP Flips): better connectivity where the quality is below each
    threshold of the sweep, no node moved. Returns a new Mesh (same points and
    point data; the cell data of the tet each new tet comes from; SweepMemory)."""
    return _run("reconnect", mesh, options)


def remove_degenerate(mesh, **options):
    """Remove Degenerate Tets: repairs the Type I-IV tets (and untangles inverted
    ones); boundary and region interfaces never change. Returns a new Mesh with
    NodeOrigin, OriginalPointId (point data), RepairType and SurfaceBound (cell
    data: the bound of each tet left because the locked surface bounds it, else 0)."""
    return _run("remove_degenerate", mesh, options)


def pseudo_elastic_deform(mesh, displacement=None, **options):
    """Pseudo-Elastic Deform: the boundary and interface nodes moved by the point
    array `displacement` (its name, or an (n, 3) array, then carried as the point
    array Displacement), the others by the pseudo-elastic solve. Returns a new Mesh
    with the moved points and the point array MeshDisplacement."""
    if displacement is not None and not isinstance(displacement, str):
        point_data = dict(mesh.point_data)
        point_data["Displacement"] = displacement
        mesh = Mesh(mesh.points, mesh.tets, point_data, mesh.cell_data, mesh.regions)
        displacement = "Displacement"
    if displacement is not None:
        options["displacement"] = displacement
    return _run("pseudo_elastic_deform", mesh, options)


def local_remesh(mesh, **options):
    """Local Remesh: reconnect, then repeat remove degenerate tets, keep the size
    (split long and collapse short edges against the target size) and reconnect;
    with displacement_array the motion of Pseudo-Elastic Deform inside, in
    substeps parts. Returns a new Mesh (kept nodes bit for bit in input order, then
    new ones; NodeOrigin, OriginalPointId, RepairType, SurfaceBound, TargetSize)."""
    return _run("local_remesh", mesh, options)


def _document(function, stage, skip=()):
    """The stage's keywords (with the core's defaults) in the function's signature and docstring."""
    table = _core.options(stage)
    signature = _inspect.signature(function)
    first = [p for p in signature.parameters.values() if p.kind is not p.VAR_KEYWORD]
    parameters = [p.replace(default=table[p.name][0]) if p.name in table else p for p in first]
    lines = []
    for keyword, (default, prop, doc, alias) in table.items():
        if keyword not in skip:
            parameters.append(_inspect.Parameter(keyword, _inspect.Parameter.KEYWORD_ONLY, default=default))
        lines.append("    %s=%r%s: %s%s" % (keyword, default, " [%s]" % prop if prop else "", doc,
                                            " (also %s=)" % alias if alias else ""))
    function.__signature__ = signature.replace(parameters=parameters)
    function.__doc__ += "\n\n    Options (None: the default):\n" + "\n".join(lines) + "\n"


_document(quality, "quality")
_document(reconnect, "reconnect")
_document(remove_degenerate, "remove_degenerate")
_document(pseudo_elastic_deform, "pseudo_elastic_deform", skip=("displacement",))
_document(local_remesh, "local_remesh")


# ----------------------------------------------------------------------------- meshio
def check_invariants(before, after, region_array=None, original_point_id_array=None, allow_moved_nodes=None,
                     volume_tolerance=None, planar_patches_may_change=None):
    """Check Mesh Invariants, the shared checker of every stage's promises (the core's
    MeshInvariants, as the filter runs it): between a stage's input `before` and its
    output `after`, conforming, no tet newly inverted, the volume kept (to
    volume_tolerance, relative; default 1e-12), the boundary and interfaces identical,
    unchanged nodes bit for bit (after's point array original_point_id_array, default
    "OriginalPointId", maps its nodes to before's; without it node i is node i), and
    every point and cell array carried. allow_moved_nodes: a moved kept node is no
    violation. planar_patches_may_change: boundary faces may differ where a planar
    patch is triangulated otherwise (flip_planar_boundary). Returns a dict: passed, violations (texts), kept, moved, created,
    deleted, volume (before, after), inverted (before, after)."""
    return _core.check_invariants(
        before.points, before.tets, before.regions, before.point_data, before.cell_data,
        after.points, after.tets, after.regions, after.point_data, after.cell_data,
        region_array, original_point_id_array, allow_moved_nodes, volume_tolerance, planar_patches_may_change)


def from_meshio(mesh, regions=None, drop_other_cells=False):
    """A Mesh from a meshio.Mesh: its tetra cells, point data and (tetra) cell data
    (numeric arrays only). Other cells raise InputError, unless drop_other_cells.
    `regions`: the name of a cell array (e.g. "gmsh:physical") to use as Mesh.regions."""
    np = _np()
    points = np.asarray(mesh.points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise InputError("the meshio mesh has %s points, not 3D ones" % (
            "%d-D" % points.shape[1] if points.ndim == 2 else "no"))
    blocks = []
    for b, block in enumerate(mesh.cells):
        if block.type == "tetra":
            blocks.append(b)
        elif len(block.data) and not drop_other_cells:
            raise InputError("the meshio mesh has %d %s cells: a localremesh.Mesh holds tetra cells only "
                             "(from_meshio(..., drop_other_cells=True) leaves them out)" % (len(block.data), block.type))
    tets = (np.concatenate([np.asarray(mesh.cells[b].data, dtype=np.int64) for b in blocks])
            if blocks else np.zeros((0, 4), np.int64))
    point_data = {name: np.asarray(v) for name, v in mesh.point_data.items() if np.asarray(v).dtype.kind in "fiub"}
    cell_data = {}
    for name, per_block in mesh.cell_data.items():
        values = [np.asarray(per_block[b]) for b in blocks]
        if values and all(v.dtype.kind in "fiub" for v in values):
            cell_data[name] = np.concatenate(values)
    region_values = None
    if regions is not None:
        if regions not in cell_data:
            raise InputError("the meshio mesh has no cell array '%s' (regions)" % regions)
        region_values = cell_data[regions]
    return Mesh(points, tets, point_data, cell_data, region_values)


def to_meshio(mesh, region_name="Region"):
    """A meshio.Mesh of one tetra block with the point and cell data (and
    Mesh.regions as the cell array `region_name`, when the mesh has regions)."""
    import meshio
    cell_data = {name: [values] for name, values in mesh.cell_data.items()}
    if mesh.regions is not None and region_name and region_name not in cell_data:
        cell_data[region_name] = [mesh.regions]
    return meshio.Mesh(mesh.points, [("tetra", mesh.tets)], point_data=dict(mesh.point_data), cell_data=cell_data)


# ----------------------------------------------------------------------------- pyvista
_VTK_TETRA = 10


def from_pyvista(grid, regions=None):
    """A Mesh from a pyvista.UnstructuredGrid (or any dataset pyvista casts to one)
    of tetrahedra only, with its numeric point and cell arrays. `regions`: the name
    of a cell array to use as Mesh.regions."""
    import pyvista
    np = _np()
    if not isinstance(grid, pyvista.UnstructuredGrid):
        grid = grid.cast_to_unstructured_grid()
    types = np.asarray(grid.celltypes)
    if np.any(types != _VTK_TETRA):
        other = np.unique(types[types != _VTK_TETRA])
        raise InputError("the grid has %d cells that are not tetrahedra (VTK cell types %s): a "
                         "localremesh.Mesh holds tetrahedra only" % (np.count_nonzero(types != _VTK_TETRA),
                                                                       ", ".join(str(t) for t in other)))
    tets = np.asarray(grid.cells, dtype=np.int64).reshape(-1, 5)[:, 1:]
    point_data = {n: np.asarray(grid.point_data[n]) for n in grid.point_data.keys()
                  if np.asarray(grid.point_data[n]).dtype.kind in "fiub"}
    cell_data = {n: np.asarray(grid.cell_data[n]) for n in grid.cell_data.keys()
                 if np.asarray(grid.cell_data[n]).dtype.kind in "fiub"}
    region_values = None
    if regions is not None:
        if regions not in cell_data:
            raise InputError("the grid has no cell array '%s' (regions)" % regions)
        region_values = cell_data[regions]
    return Mesh(np.asarray(grid.points, dtype=np.float64), tets, point_data, cell_data, region_values)


def to_pyvista(mesh, region_name="Region"):
    """A pyvista.UnstructuredGrid of the tets with the point and cell data, the
    regions as the cell array `region_name` (when the mesh has regions) and the
    summary as field data (each entry's values in component order)."""
    import pyvista
    np = _np()
    cells = np.hstack([np.full((len(mesh.tets), 1), 4, np.int64), mesh.tets]).ravel()
    grid = pyvista.UnstructuredGrid(cells, np.full(len(mesh.tets), _VTK_TETRA, np.uint8), mesh.points)
    for name, values in mesh.point_data.items():
        grid.point_data[name] = values
    for name, values in mesh.cell_data.items():
        grid.cell_data[name] = values
    if mesh.regions is not None and region_name and region_name not in mesh.cell_data:
        grid.cell_data[region_name] = mesh.regions
    for name, values in mesh.summary.items():
        grid.field_data[name] = np.array(list(values.values()))
    return grid
