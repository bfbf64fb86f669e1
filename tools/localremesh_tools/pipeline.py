"""ParaView pipeline helpers for pvpython scripts (the tests, examples and
benchmarks): load the plugin, wrap a VTK grid in a proxy, run a filter, read a
result's arrays as numpy. ParaView is imported when a function is called, so
that importing this module costs nothing."""
import time

import numpy as np


def load_plugin(path, needs=()):
    """Loads the LocalRemesh plugin into paraview.simple (its filters become
    simple.LocalRemesh, ...); exits with an ERROR line when a filter of `needs`
    is missing from it. Returns paraview.simple."""
    from paraview import simple
    simple.LoadPlugin(path, remote=False, ns=vars(simple))
    missing = [name for name in needs if not hasattr(simple, name)]
    if missing:
        raise SystemExit("ERROR: the plugin %s has no %s" % (path, ", ".join(missing)))
    return simple


def has_filter(name):
    """Whether the loaded plugins have a filter of this pvpython name."""
    from paraview import simple
    return hasattr(simple, name)


def producer(grid):
    """A TrivialProducer proxy holding the VTK data object `grid`, updated."""
    from paraview import simple
    source = simple.TrivialProducer()
    source.GetClientSideObject().SetOutput(grid)
    source.UpdatePipeline()
    return source


def fetch(proxy):
    """The proxy's output, updated, as a client-side copy."""
    from paraview import servermanager
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy)


def run_filter(proxy, repeat=1):
    """Updates proxy; returns (a copy of its output, wall seconds of the update:
    the least of `repeat` updates of the same input, which give the same output)."""
    from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
    seconds = []
    for _ in range(repeat):
        proxy.GetClientSideObject().Modified()  # (runs again: the filter, and the proxy's update check)
        proxy.SMProxy.MarkModified(proxy.SMProxy)
        start = time.perf_counter()
        proxy.UpdatePipeline()
        seconds.append(time.perf_counter() - start)
    copy = vtkUnstructuredGrid()
    copy.DeepCopy(proxy.GetClientSideObject().GetOutputDataObject(0))
    return copy, min(seconds)


def delete(*proxies):
    from paraview import simple
    for proxy in proxies:
        simple.Delete(proxy)


def save_vtu(grid, path):
    """Writes a VTK grid with ParaView's writer (inline binary data)."""
    from paraview import simple
    source = producer(grid)
    simple.SaveData(path, proxy=source, DataMode="Binary")
    delete(source)


def write_pvd(path, entries):
    """A ParaView collection (.pvd) of (time, relative .vtu path)."""
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">\n'
                '  <Collection>\n')
        for t, name in entries:
            f.write('    <DataSet timestep="%r" group="" part="0" file="%s"/>\n' % (t, name))
        f.write("  </Collection>\n</VTKFile>\n")


# ----------------------------------------------------------------------------- arrays as numpy
def _numpy(array, what, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    assert array is not None, "no %s array %s" % (what, name)
    return vtk_to_numpy(array)


def point_array(data, name):
    return _numpy(data.GetPointData().GetArray(name), "point", name)


def cell_array(data, name):
    return _numpy(data.GetCellData().GetArray(name), "cell", name)


def field_array(data, name):
    return _numpy(data.GetFieldData().GetArray(name), "field", name)


def field_tuple(data, name):
    """The first tuple of a field array, as a numpy array (asserts it is there)."""
    array = data.GetFieldData().GetArray(name)
    assert array is not None, "no field array " + name
    return np.array(array.GetTuple(0))


def field(data, name, default=None):
    """The first tuple of a field array, as a tuple (default when absent or empty)."""
    array = data.GetFieldData().GetArray(name)
    if array is None or array.GetNumberOfTuples() == 0:
        return default
    return tuple(array.GetTuple(0))


def component_names(data, name):
    array = data.GetFieldData().GetArray(name)
    return [array.GetComponentName(k) for k in range(array.GetNumberOfComponents())]


def points_of(data):
    """The points of a grid as an (n, 3) float64 array (a copy)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)


def tets_of(data):
    """The connectivity of a tet-only grid as an (m, 4) int64 array."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    cells = data.GetCells()
    if not np.all(np.diff(vtk_to_numpy(cells.GetOffsetsArray())) == 4):
        raise ValueError("not a tet-only mesh")
    return vtk_to_numpy(cells.GetConnectivityArray()).reshape(-1, 4).astype(np.int64, copy=False)
