"""meshio's formats to and from VTK grids: the reader (meshio's, one format after
the other), the grid of a meshio mesh, and the meshio mesh of an output grid with the
input's cell blocks, sets and Gmsh entity tags carried over."""
import contextlib
import io
import sys

from .common import PARENT, REGION_ARRAYS, SET_REGION, Failure, one_line


def read_meshio(path, formats, result, quiet=False):
    """Reads with meshio's reader for each format in turn (not meshio.read, which prints
    and exits when none can read the file). Quiet: without meshio's warnings."""
    import numpy as np
    from meshio._helpers import reader_map
    fix_gmsh22_element_data()
    reasons = []
    for file_format in formats:
        if file_format not in reader_map:
            reasons.append("unknown format %s" % file_format)
            continue
        try:
            with contextlib.redirect_stdout(io.StringIO()), \
                    contextlib.redirect_stderr(io.StringIO() if quiet else sys.stderr):
                mesh = reader_map[file_format](path)
            break
        except Exception as error:  # meshio raises many kinds
            reasons.append("%s: %s" % (file_format, one_line(str(error)) or type(error).__name__))
    else:
        raise Failure("cannot read %s (%s)" % (path, "; ".join(reasons) or "no reader"))
    result.format, result.mesh = file_format, mesh
    sizes = [len(block.data) for block in mesh.cells]
    result.block_of_cell = np.repeat(np.arange(len(sizes)), sizes)
    return meshio_to_grid(mesh)


def fix_gmsh22_element_data():
    """meshio 7's Gmsh 2.2 reader splits $ElementData by the lengths of (type, cells)
    pairs (2) instead of the cell blocks: give it the lengths of the blocks."""
    import numpy as np
    from meshio.gmsh import _gmsh22

    def cell_data_from_raw(cells, cell_data_raw):
        sizes = [len(c[1]) if isinstance(c, tuple) else len(c) for c in cells]
        return {name: np.split(d, np.cumsum(sizes)[:-1]) for name, d in cell_data_raw.items()}

    _gmsh22.cell_data_from_raw = cell_data_from_raw


def meshio_to_grid(mesh):
    import numpy as np
    from meshio._vtk_common import meshio_to_vtk_type, vtk_to_meshio_order
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints, vtkUnsignedCharArray
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkUnstructuredGrid

    grid = vtkUnstructuredGrid()
    xyz = np.asarray(mesh.points, dtype=np.float64)
    if xyz.shape[1] == 2:
        xyz = np.column_stack([xyz, np.zeros(len(xyz))])
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz), deep=True))
    grid.SetPoints(points)
    types, offsets, connectivity, start = [], [np.zeros(1, np.int64)], [], 0
    for block in mesh.cells:
        if block.type not in meshio_to_vtk_type or block.type == "polyhedron":
            raise Failure("cells of type %s are not supported" % block.type)
        vtk_type = meshio_to_vtk_type[block.type]
        data = np.asarray(block.data, dtype=np.int64)
        order = vtk_to_meshio_order(vtk_type)
        if order is not None:  # meshio's order -> VTK's (the wedge)
            data = data[:, np.argsort(order)]
        n, k = data.shape
        types.append(np.full(n, vtk_type, np.uint8))
        offsets.append(start + k * np.arange(1, n + 1, dtype=np.int64))
        connectivity.append(data.ravel())
        start += n * k
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.concatenate(offsets), deep=True),
                  numpy_to_vtkIdTypeArray(np.concatenate(connectivity) if connectivity else np.zeros(0, np.int64), deep=True))
    cell_types = vtkUnsignedCharArray()
    cell_types.DeepCopy(numpy_to_vtk(np.concatenate(types) if types else np.zeros(0, np.uint8)))
    grid.SetCells(cell_types, cells)

    def add(target, name, values):
        values = np.asarray(values)
        if values.dtype.kind not in "biuf":
            return  # strings and objects have no VTK array here
        if values.dtype.kind == "b":
            values = values.astype(np.int8)
        values = np.ascontiguousarray(values.reshape(len(values), -1) if values.ndim > 2 else values)
        array = numpy_to_vtk(values, deep=True)
        array.SetName(name)
        target.AddArray(array)

    for name, values in mesh.point_data.items():
        if name != "gmsh:dim_tags":  # entity tags, rebuilt on write
            add(grid.GetPointData(), name, values)
    for name, blocks in mesh.cell_data.items():
        add(grid.GetCellData(), name, np.concatenate([np.asarray(b) for b in blocks]))
    add(grid.GetCellData(), PARENT, np.arange(grid.GetNumberOfCells(), dtype=np.int64))
    sets = [(name, blocks) for name, blocks in mesh.cell_sets.items() if not name.startswith("gmsh:")]
    if sets and not any(name in mesh.cell_data for name in REGION_ARRAYS):
        starts = np.concatenate([[0], np.cumsum([len(b.data) for b in mesh.cells])])
        member = np.zeros((starts[-1], len(sets)), bool)
        for column, (_, blocks) in enumerate(sets):
            for b, ids in enumerate(blocks):
                if ids is not None and len(ids):
                    member[starts[b] + np.asarray(ids, dtype=np.int64), column] = True
        region = np.unique(member, axis=0, return_inverse=True)[1].ravel().astype(np.int32)
        add(grid.GetCellData(), SET_REGION, region)
    return grid


def block_keys(cell_types, parent, result, gmsh41, geometrical, by_type):
    """One key per output cell; cells of one key form one meshio cell block: the block of
    the input cell they come from (new cells: their parent's), else their type."""
    import numpy as np
    if parent is not None and result.block_of_cell is not None and not by_type:
        keys = [result.block_of_cell[parent], cell_types]
    else:
        keys = [cell_types]
    if gmsh41 and geometrical is not None:
        keys.append(geometrical)  # a 4.1 block is one entity
    return np.stack(keys, axis=1)




class OutputGrid:
    """An output grid's arrays as numpy: points, cells (offsets, connectivity, types),
    its cell arrays without this command's own, and their parents (input cells)."""

    def __init__(self, grid):
        import numpy as np
        from vtkmodules.util.numpy_support import vtk_to_numpy
        self.grid = grid
        self.xyz = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
        cells = grid.GetCells()
        self.offsets = vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64)
        self.connectivity = vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64)
        self.cell_types = vtk_to_numpy(grid.GetCellTypesArray()).astype(np.int64)
        self.cell_arrays = {}
        for i in range(grid.GetCellData().GetNumberOfArrays()):
            array = grid.GetCellData().GetArray(i)
            if array is not None and array.GetName():
                self.cell_arrays[array.GetName()] = vtk_to_numpy(array)
        self.parent = self.cell_arrays.pop(PARENT, None)
        self.cell_arrays.pop(SET_REGION, None)


def grid_to_meshio(grid, result, out_format):
    """The meshio mesh of an output grid: cell blocks of the input kept (new cells in their
    parent's block), point/cell data, point and cell sets mapped back, Gmsh entity tags rebuilt.
    Returns (mesh, names of the cell arrays left out)."""
    import meshio
    out = OutputGrid(grid)
    source = result.mesh
    dropped = []
    if out_format == "gmsh22":
        # meshio 7's Gmsh 2.2 reader cannot read $ElementData (it splits the data by the
        # wrong lengths): keep the cell data the input had, so that the file reads back
        # wherever the input did; the tags are not $ElementData.
        had = set(source.cell_data) if source is not None else set()
        dropped = sorted(n for n in out.cell_arrays if n not in had and n not in ("gmsh:physical", "gmsh:geometrical"))
        for name in dropped:
            del out.cell_arrays[name]
    blocks, members = cell_blocks(out, result, out_format)
    cell_data = output_cell_data(out, source, members)
    point_data, original = output_point_data(out, source)
    point_sets, cell_sets = output_sets(out, result, members, original, out_format)
    if out_format in ("gmsh", "gmsh22"):
        gmsh_tags(blocks, members, cell_data, point_data, source, original, len(out.xyz))
    mesh = meshio.Mesh(out.xyz, blocks, point_data=point_data, cell_data=cell_data,
                       field_data=dict(source.field_data) if source is not None else {},
                       point_sets=point_sets, cell_sets=cell_sets)
    return mesh, dropped


def cell_blocks(out, result, out_format):
    """The meshio cell blocks of the output, and the output cells of each."""
    import meshio
    import numpy as np
    from meshio._vtk_common import vtk_to_meshio_order, vtk_to_meshio_type
    # meshio's Abaqus writer repeats a set's *ELSET for each block it spans, and its reader
    # keeps the last: one block per cell type there.
    keys = block_keys(out.cell_types, out.parent, result, out_format == "gmsh",
                      out.cell_arrays.get("gmsh:geometrical"), by_type=out_format == "abaqus")
    unique_keys, block_of = np.unique(keys, axis=0, return_inverse=True)
    block_of = block_of.ravel()
    blocks, members = [], []
    for b in range(len(unique_keys)):
        idx = np.nonzero(block_of == b)[0]
        vtk_type = int(out.cell_types[idx[0]])
        if vtk_type not in vtk_to_meshio_type or vtk_type == 42:
            raise Failure("cannot write cells of VTK type %d to %s" % (vtk_type, out_format))
        k = int(out.offsets[idx[0] + 1] - out.offsets[idx[0]])
        data = out.connectivity[out.offsets[idx][:, None] + np.arange(k)]
        order = vtk_to_meshio_order(vtk_type)
        if order is not None:
            data = data[:, order]
        blocks.append(meshio.CellBlock(vtk_to_meshio_type[vtk_type], data))
        members.append(idx)
    return blocks, members


def source_shape(source, data, name):
    """The shape of one value of the input's array `name` (data: its point or cell data)."""
    import numpy as np
    if source is not None and name in data:
        sample = data[name][0] if isinstance(data[name], list) else data[name]
        return np.asarray(sample).shape[1:]
    return None


def output_cell_data(out, source, members):
    cell_data = {}
    for name, values in out.cell_arrays.items():
        shape = source_shape(source, source.cell_data, name) if source is not None else None
        cell_data[name] = [values[idx].reshape((len(idx),) + shape) if shape else values[idx] for idx in members]
    return cell_data


def output_point_data(out, source):
    """(the point data, the input node of each output node or None)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    point_data = {}
    original = None
    for i in range(out.grid.GetPointData().GetNumberOfArrays()):
        array = out.grid.GetPointData().GetArray(i)
        if array is None or not array.GetName():
            continue
        values = vtk_to_numpy(array)
        shape = source_shape(source, source.point_data, array.GetName()) if source is not None else None
        point_data[array.GetName()] = values.reshape((len(values),) + shape) if shape else values
        if array.GetName() == "OriginalPointId":
            original = values.astype(np.int64)
    if original is None and source is not None and len(source.points) == len(out.xyz):
        original = np.arange(len(out.xyz))  # no node changed
    return point_data, original


def output_sets(out, result, members, original, out_format):
    """The input's point and cell sets, mapped to the output's nodes and cells."""
    import numpy as np
    source, parent = result.mesh, out.parent
    point_sets, cell_sets = {}, {}
    if source is not None and original is not None:
        kept = original >= 0
        for name, ids in source.point_sets.items():
            member = np.zeros(len(source.points), bool)
            member[np.asarray(ids, dtype=np.int64)] = True
            point_sets[name] = np.nonzero(kept & member[np.where(kept, original, 0)])[0]
    if source is not None and parent is not None:
        starts = np.concatenate([[0], np.cumsum([len(b.data) for b in source.cells])])
        for name, per_block in source.cell_sets.items():
            if name == "gmsh:bounding_entities":
                if out_format == "gmsh":
                    cell_sets[name] = [per_block[result.block_of_cell[parent[idx[0]]]] for idx in members]
                continue
            member = np.zeros(starts[-1], bool)
            for b, ids in enumerate(per_block):
                if ids is not None and len(ids):
                    member[starts[b] + np.asarray(ids, dtype=np.int64)] = True
            cell_sets[name] = [np.nonzero(member[parent[idx]])[0] for idx in members]
    return point_sets, cell_sets


def gmsh_tags(blocks, members, cell_data, point_data, source, original, n_points):
    """Gmsh needs physical and geometrical tags per cell and, in 4.1, the entity (dim, tag)
    of every node: kept nodes keep theirs, a new node takes the volume of a tet around it.
    Meshes from other formats get one entity per cell block."""
    import numpy as np
    if "gmsh:geometrical" not in cell_data:
        cell_data["gmsh:geometrical"] = [np.full(len(idx), b + 1, np.int32) for b, idx in enumerate(members)]
    if "gmsh:physical" not in cell_data:
        cell_data["gmsh:physical"] = [g.copy() for g in cell_data["gmsh:geometrical"]]
    dim_tags = np.full((n_points, 2), -1, np.int64)
    if source is not None and "gmsh:dim_tags" in source.point_data and original is not None:
        kept = original >= 0
        dim_tags[kept] = np.asarray(source.point_data["gmsh:dim_tags"])[original[kept]]
    # Nodes without an entity (new nodes; all of a file without them): that of the lowest-
    # dimensional cell using them (a new node is inside the volume: its tet's).
    pairs = sorted(zip(blocks, cell_data["gmsh:geometrical"]), key=lambda bg: bg[0].dim)
    for block, geometrical in pairs:
        for column in block.data.T:
            free = dim_tags[column, 0] < 0
            dim_tags[column[free], 0] = block.dim
            dim_tags[column[free], 1] = np.asarray(geometrical)[free]
    # Gmsh 4.1 lists the entities of the nodes only (meshio): every entity of the cells
    # needs a node of its own.
    for block, geometrical in pairs:
        for tag in np.unique(geometrical):
            if not np.any((dim_tags[:, 0] == block.dim) & (dim_tags[:, 1] == tag)):
                node = block.data[np.asarray(geometrical) == tag][0, 0]
                dim_tags[node] = (block.dim, tag)
    dim_tags[dim_tags[:, 0] < 0] = (0, 0)
    point_data["gmsh:dim_tags"] = dim_tags


