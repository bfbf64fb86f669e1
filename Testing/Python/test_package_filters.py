"""pvpython: the Python package localremesh (python/, built into <build>/python) against
the ParaView filters on the same input: the points, the connectivity, every point and
cell array and the summary (the field data, less the seconds) bit for bit, for every
stage with the defaults and with other options, with regions, the motion inside Local
Remesh and a loop through the sweep memory; and the package's defaults are the
proxies'. PYTHONPATH: <build>/python and Testing/Python/package (its meshes)."""
import unittest

import lrtest
import numpy as np
from lrtest import meshes, servermanager, simple
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import kuhn
import localremesh as lr

FILTERS = {"quality": "ComputeEENEQuality", "reconnect": "ReconnectDPFlips",
           "remove_degenerate": "RemoveDegenerateTets", "pseudo_elastic_deform": "PseudoElasticDeform",
           "local_remesh": "LocalRemesh"}
FUNCTIONS = {"quality": lr.quality, "reconnect": lr.reconnect, "remove_degenerate": lr.remove_degenerate,
             "pseudo_elastic_deform": lr.pseudo_elastic_deform, "local_remesh": lr.local_remesh}


def block_mesh(n=6, regions=False):
    """JitteredBlock(n) with a linear field, integer, float32 and vector point arrays, a
    cell array, a displacement D (a shear, prescribed on the boundary) and, with
    `regions`, the cell array Material either side of x = n/2."""
    points, tets = kuhn.jittered_block(n)
    d = np.zeros_like(points)
    d[:, 0] = 0.5 * points[:, 2] / points[:, 2].max()
    point_data = {"x": points[:, 0].copy(), "ids": np.arange(len(points), dtype=np.int32),
                  "single": points[:, 1].astype(np.float32), "vector": 2.0 * points, "D": d,
                  "size": 0.8 + 0.1 * points[:, 0]}
    cell_data = {"cell": np.arange(len(tets), dtype=np.int32)}
    if regions:
        cell_data["Material"] = (points[tets].mean(axis=1)[:, 0] >= n / 2).astype(np.int32)
    return lr.Mesh(points, tets, point_data, cell_data)


def to_grid(mesh):
    grid = meshes.to_unstructured_grid(mesh.points, mesh.tets)
    for data, arrays in ((grid.GetPointData(), mesh.point_data), (grid.GetCellData(), mesh.cell_data)):
        for name, values in arrays.items():
            array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
            array.SetName(name)
            data.AddArray(array)
    return grid


def from_grid(grid):
    """(points, tets, {point arrays}, {cell arrays}, {field data name: values}) of a filter's output."""
    points, tets = meshes.grid_arrays(grid)
    arrays = []
    for data in (grid.GetPointData(), grid.GetCellData()):
        arrays.append({data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())})
    fd = grid.GetFieldData()
    field = {}
    for i in range(fd.GetNumberOfArrays()):
        a = fd.GetArray(i)
        field[a.GetName()] = ([a.GetComponentName(c) for c in range(a.GetNumberOfComponents())],
                              [a.GetComponent(t, c) for t in range(a.GetNumberOfTuples())
                               for c in range(a.GetNumberOfComponents())])
    return points, tets, arrays[0], arrays[1], field


def set_properties(proxy, stage, options):
    table = lr.options(stage)
    for keyword, value in options.items():
        prop = table[keyword][1]
        if keyword == "displacement":
            proxy.DisplacementArray = ["POINTS", value]
        elif isinstance(value, bool):
            setattr(proxy, prop, int(value))
        else:
            setattr(proxy, prop, value)


class Comparison(unittest.TestCase):
    def run_both(self, stage, mesh, options, source=None):
        """The filter on `mesh` (or on the proxy `source`) and the package; returns both."""
        if source is None:
            source = lrtest.producer(to_grid(mesh))
        proxy = getattr(simple, FILTERS[stage])(Input=source)
        set_properties(proxy, stage, options)
        grid = lrtest.fetch(proxy)
        return proxy, from_grid(grid), FUNCTIONS[stage](mesh, **options)

    def assert_same(self, stage, mesh, options, source=None, label=""):
        proxy, (points, tets, point_arrays, cell_arrays, field), out = self.run_both(stage, mesh, options, source)
        what = "%s %s %s" % (stage, options, label)
        if stage == "quality":
            # the filter's output is its input plus the arrays quality() gives
            np.testing.assert_array_equal(points, mesh.points)
            self.assertEqual(set(cell_arrays) - set(mesh.cell_data), set(out), what)
            for name, values in out.items():
                np.testing.assert_array_equal(values, cell_arrays[name], err_msg="%s %s" % (what, name))
            summary = out.summary
        else:
            np.testing.assert_array_equal(out.points, points, err_msg=what)
            np.testing.assert_array_equal(out.tets, tets, err_msg=what)
            self.assertEqual(set(out.point_data), set(point_arrays), what)
            self.assertEqual(set(out.cell_data), set(cell_arrays), what)
            for mine, theirs in ((out.point_data, point_arrays), (out.cell_data, cell_arrays)):
                for name, values in mine.items():
                    if theirs[name].dtype == np.float32:
                        # VTK keeps a float array float (each new node's value rounded to it,
                        # and interpolated from rounded ones), the API in double
                        np.testing.assert_allclose(values, theirs[name], rtol=1e-6, atol=1e-6 * np.abs(values).max(),
                                                   err_msg="%s %s" % (what, name))
                        continue
                    np.testing.assert_array_equal(values, theirs[name], err_msg="%s %s" % (what, name))
                    # integral in VTK: int64 here; floating: float64
                    self.assertEqual(values.dtype.kind == "f", theirs[name].dtype.kind == "f", (what, name))
            summary = out.summary
        self.assertEqual(set(summary), set(field), what)
        for name, entry in summary.items():
            components, values = field[name]
            if name.endswith("Seconds"):
                continue
            if name.endswith("Statistics"):
                # Compute EE/NE Quality sums the mean per SMP thread and merges the sums
                # (the last bits vary with the threads); the API sums in order
                mean = list(entry).index("Mean")
                self.assertAlmostEqual(list(entry.values())[mean], values[mean], delta=1e-13 * abs(values[mean]))
                values = values[:mean] + [list(entry.values())[mean]] + values[mean + 1:]
            self.assertEqual(list(entry.values()), values, (what, name))
            if any(components):
                self.assertEqual(list(entry), components, (what, name))
        return proxy, out

    def test_every_stage_with_the_defaults(self):
        mesh = block_mesh()
        for stage in FILTERS:
            options = {"displacement": "D"} if stage == "pseudo_elastic_deform" else {}
            self.assert_same(stage, mesh, options)

    def test_every_stage_with_other_options(self):
        mesh = block_mesh()
        cases = {
            "quality": [{"se_threshold": 0.3, "ne_threshold": 0.1, "eas_threshold": 0.35, "ee_threshold": 0.25}],
            "reconnect": [{"objective": "SF", "threshold_sweep": [0.15, 0.3], "max_ring_size": 5,
                           "multi_face_removal": False, "minimum_improvement": 0.01}],
            "remove_degenerate": [{"eas_threshold": 0.3, "se_threshold": 0.25, "objective": "NSR",
                                   "type_i_break_point": "Nearest", "max_passes": 3},
                                  {"try_all_repairs": True, "reconnect_between_passes": False,
                                   "reconnect_each_repair": False}],
            "pseudo_elastic_deform": [{"displacement": "D", "rigid_layers": 1, "relax_below": 0.0,
                                       "solver": "ConjugateGradient", "preconditioner": "Jacobi",
                                       "tolerance": 1e-9, "warm_start": True, "stiffening_exponent": 1.0},
                                      {"displacement": "D", "solver": "Direct", "motion_reach": 2.0},
                                      {"displacement": "D", "preconditioner": "IncompleteCholesky",
                                       "solver": "ConjugateGradient", "max_iterations": 500}],
            "local_remesh": [{"objective": "Min sine of dihedral angles", "threshold_sweep": [0.2, 0.4],
                              "max_iterations": 2, "split_above": 2.0, "collapse_below": 0.5,
                              "eas_threshold": 0.25, "type_i_break_point": "Nearest"},
                             {"keep_size": False, "max_passes": 2, "reconnect_each_repair": False},
                             {"size_array": "size", "max_iterations": 1},
                             {"displacement_array": "D", "substeps": 2, "rigid_layers": 1, "relax_below": 0.5},
                             {"displacement_array": "D", "motion_reach": 1.5}],
        }
        for stage, runs in cases.items():
            for options in runs:
                self.assert_same(stage, mesh, options)

    def test_tets_given_up_for_the_locked_surface(self):
        mesh = lr.Mesh(*kuhn.knife_prism(6.0))
        for stage in ("remove_degenerate", "local_remesh"):
            _, out = self.assert_same(stage, mesh, {})
            self.assertGreaterEqual(np.count_nonzero(out.cell_data["SurfaceBound"] > 0), 4, stage)

    def test_regions(self):
        mesh = block_mesh(regions=True)
        for stage in ("reconnect", "remove_degenerate", "pseudo_elastic_deform", "local_remesh"):
            options = {"region_array": "Material"}
            if stage == "pseudo_elastic_deform":
                options["displacement"] = "D"
            self.assert_same(stage, mesh, options)
        self.assert_same("local_remesh", mesh, {"region_array": "Material", "displacement_array": "D"})

    def test_a_loop_through_the_sweep_memory_and_the_target_size(self):
        """Each stage's output, the filter's and the package's, fed to the next stage."""
        mesh = block_mesh(5)
        source = None
        for stage, options in (("reconnect", {}), ("reconnect", {}), ("remove_degenerate", {}),
                               ("pseudo_elastic_deform", {"displacement": "D"}), ("local_remesh", {}),
                               ("local_remesh", {}), ("reconnect", {})):
            proxy, mesh = self.assert_same(stage, mesh, options, source, label="(in the loop)")
            source = proxy

    def test_bad_input_in_the_filters_words(self):
        from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkStringOutputWindow
        mesh = block_mesh(3)
        nan = block_mesh(3)
        nan.points[5, 2] = np.nan
        cases = [("local_remesh", mesh, {"split_above": 1.0}), ("local_remesh", mesh, {"size_array": "nope"}),
                 ("local_remesh", mesh, {"size_array": "vector"}), ("reconnect", mesh, {"region_array": "nope"}),
                 ("remove_degenerate", nan, {}), ("pseudo_elastic_deform", mesh, {"displacement": "x"}),
                 ("local_remesh", mesh, {"displacement_array": "nope"})]
        window = vtkStringOutputWindow()
        previous = vtkOutputWindow.GetInstance()
        vtkOutputWindow.SetInstance(window)
        verbosity = vtkLogger.GetCurrentVerbosityCutoff()
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        try:
            for stage, bad, options in cases:
                with self.assertRaises(lr.InputError) as raised:
                    FUNCTIONS[stage](bad, **options)
                seen = len(window.GetOutput())
                proxy = getattr(simple, FILTERS[stage])(Input=lrtest.producer(to_grid(bad)))
                set_properties(proxy, stage, options)
                proxy.UpdatePipeline()
                said = " ".join(window.GetOutput()[seen:].split())
                self.assertIn(str(raised.exception), said, (stage, options))
        finally:
            vtkOutputWindow.SetInstance(previous)
            vtkLogger.SetStderrVerbosity(verbosity)

    def test_defaults_are_the_proxies(self):
        for stage, name in FILTERS.items():
            proxy = getattr(servermanager.filters, name)()
            for keyword, (default, prop, _) in lr.options(stage).items():
                if not prop or prop == "DisplacementArray":
                    continue  # threads: the API's; DisplacementArray: the filter has no default array
                value = proxy.GetPropertyValue(prop)
                if isinstance(default, list):
                    self.assertEqual(list(value), default, (stage, keyword))
                elif isinstance(default, bool):
                    self.assertEqual(value, int(default), (stage, keyword))
                elif default is None:
                    self.assertEqual(value, "(none)", (stage, keyword))
                else:
                    self.assertEqual(value, default, (stage, keyword))


if __name__ == "__main__":
    unittest.main()
