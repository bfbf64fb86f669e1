"""pvpython tests of Local Remesh, each result checked by Check Mesh Invariants."""
import unittest

import lrtest
import numpy as np
from lrtest import simple
from test_reconnect import counts, invariants, with_arrays, with_wedge
from test_remove_degenerate import degenerate_count


def type_counts(data, name):
    return lrtest.field_tuple(data, name)  # NotATet, Fine, Type I-IV, Inverted


class LocalRemeshOnDeformedMeshes(unittest.TestCase):
    """The §3.2 deformations and the sphere moved in its duct."""

    @classmethod
    def setUpClass(cls):
        cls.results = {}
        for kind in ("compress", "stretch", "shear", "sphere"):
            if kind == "sphere":
                points, tets = lrtest.meshes.sphere_in_duct(0.2, 0.3, lrtest.OUTPUT)
            else:
                points, tets = lrtest.meshes.cube_mesh(0.1, kind, lrtest.OUTPUT)
            source = lrtest.producer(with_arrays(points, tets))
            remeshed = simple.LocalRemesh(Input=source)
            cls.results[kind] = (source, remeshed, lrtest.fetch(remeshed), points)

    def test_every_invariant_holds(self):
        for kind, (source, remeshed, _, _) in self.results.items():
            passed, violations, _ = invariants(source, remeshed, AllowMovedNodes=1)
            self.assertTrue(passed, (kind, violations))

    def test_no_degenerate_tet_with_an_interior_node_is_left(self):
        for kind, (source, remeshed, out, _) in self.results.items():
            self.assertGreater(degenerate_count(source, interior_only=True), 0, kind)
            self.assertEqual(degenerate_count(remeshed, interior_only=True), 0, kind)
            before, after = lrtest.field_tuple(out, "DegenerateInterior")
            self.assertEqual(after, 0, kind)
            # the summary counts what Compute EE/NE Quality finds
            quality = lrtest.fetch(simple.ComputeEENEQuality(Input=remeshed))
            np.testing.assert_array_equal(type_counts(out, "DegenerateTypeCountsAfter"),
                                          lrtest.field_tuple(quality, "DegenerateTypeCounts"), kind)
            quality_in = lrtest.fetch(simple.ComputeEENEQuality(Input=source))
            np.testing.assert_array_equal(type_counts(out, "DegenerateTypeCountsBefore"),
                                          lrtest.field_tuple(quality_in, "DegenerateTypeCounts"), kind)
            dihedral = lrtest.field_tuple(out, "MinDihedralAngle")
            self.assertGreater(dihedral[1], dihedral[0], kind)
            self.assertAlmostEqual(dihedral[1], lrtest.cell_array(quality, "MinDihedralAngle").min(), places=9)
            objective = lrtest.field_tuple(out, "ObjectiveMinimum")
            self.assertGreater(objective[1], objective[0], kind)

    def test_size_is_kept_and_written(self):
        for kind, (_, _, out, points) in self.results.items():
            size = lrtest.vtk_to_numpy(out.GetPointData().GetArray("TargetSize"))
            self.assertTrue(np.all(size > 0), kind)
            self.assertLess(abs(out.GetNumberOfPoints() - len(points)), 0.1 * len(points), kind)
            splits, collapses, _, _ = lrtest.field_tuple(out, "SizeChanges")
            repair = lrtest.cell_array(out, "RepairType")
            self.assertTrue(np.all((repair >= 0) & (repair <= 9)), kind)
            if kind == "stretch":  # (elsewhere later changes may replace every tet a split made)
                self.assertTrue(splits > 0 and np.any(repair == 8), kind)
            seconds = lrtest.field_tuple(out, "StageSeconds")
            self.assertGreaterEqual(seconds[3], seconds[:3].sum() * 0.99, kind)

    def test_nodes_are_reported_and_kept_nodes_are_bit_identical(self):
        for kind, (_, _, out, points) in self.results.items():
            origin = lrtest.vtk_to_numpy(out.GetPointData().GetArray("NodeOrigin"))
            original = lrtest.vtk_to_numpy(out.GetPointData().GetArray("OriginalPointId"))
            xyz = lrtest.vtk_to_numpy(out.GetPoints().GetData())
            kept = origin == 0
            np.testing.assert_array_equal(xyz[kept], points[original[kept]])
            moved, created, deleted = lrtest.field_tuple(out, "NodeChanges")
            self.assertEqual(created, np.count_nonzero(origin == 1), kind)
            self.assertEqual(moved, np.count_nonzero(origin == 2), kind)
            self.assertEqual(len(points) - deleted, np.count_nonzero(original >= 0), kind)

    def test_every_array_is_carried_and_a_linear_field_stays_exact(self):
        for kind, (_, _, out, _) in self.results.items():
            xyz = lrtest.vtk_to_numpy(out.GetPoints().GetData())
            pressure = lrtest.vtk_to_numpy(out.GetPointData().GetArray("Pressure"))
            np.testing.assert_allclose(pressure, 2.0 * xyz[:, 0] + 1.0, rtol=0, atol=1e-12, err_msg=kind)
            self.assertIsNotNone(out.GetCellData().GetArray("InputCell"))
            self.assertEqual(out.GetFieldData().GetArray("SolverStep").GetValue(0), 42)


class LocalRemeshOptions(unittest.TestCase):
    def setUp(self):
        points, tets = lrtest.meshes.cube_mesh(0.1, "shear", lrtest.OUTPUT)
        self.points, self.tets = points, tets
        self.source = lrtest.producer(with_arrays(points, tets))

    def test_size_array_is_used_and_carried(self):
        # a target of half the mesh's edge: many more splits, carried as TargetSize
        computed = lrtest.fetch(simple.LocalRemesh(Input=self.source))
        size = lrtest.vtk_to_numpy(computed.GetPointData().GetArray("TargetSize"))
        from vtkmodules.util.numpy_support import numpy_to_vtk
        grid = with_arrays(self.points, self.tets)
        halved = numpy_to_vtk(0.5 * self.mean_edge_at_nodes(), deep=True)
        halved.SetName("Fine")
        grid.GetPointData().AddArray(halved)
        source = lrtest.producer(grid)
        fine = lrtest.fetch(simple.LocalRemesh(Input=source, SizeArray="Fine"))
        self.assertGreater(lrtest.field_tuple(fine, "SizeChanges")[0], lrtest.field_tuple(computed, "SizeChanges")[0])
        self.assertGreater(fine.GetNumberOfPoints(), computed.GetNumberOfPoints())
        passed, violations, _ = invariants(source, simple.LocalRemesh(Input=source, SizeArray="Fine"),
                                           AllowMovedNodes=1)
        self.assertTrue(passed, violations)
        np.testing.assert_allclose(
            lrtest.vtk_to_numpy(fine.GetPointData().GetArray("TargetSize")),
            lrtest.vtk_to_numpy(fine.GetPointData().GetArray("Fine")), rtol=1e-12)
        self.assertEqual(len(size), computed.GetNumberOfPoints())

    def mean_edge_at_nodes(self):
        edges = self.tets[:, [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]].reshape(-1, 2)
        length = np.linalg.norm(self.points[edges[:, 0]] - self.points[edges[:, 1]], axis=1)
        total = np.bincount(edges.ravel(), np.repeat(length, 2), minlength=len(self.points))
        return total / np.bincount(edges.ravel(), minlength=len(self.points))

    def size_at_nodes(self):
        """The geometric mean of the mean edge and the edge of a regular tet of
        the mean volume (times 1.07, kEdgePerVolumeLength) at each node."""
        a, b, c, d = (self.points[self.tets[:, i]] for i in range(4))
        volume = np.abs(np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a)) / 6
        nodes = self.tets.ravel()
        mean_volume = (np.bincount(nodes, np.repeat(volume, 4), minlength=len(self.points)) /
                       np.bincount(nodes, minlength=len(self.points)))
        return np.sqrt(self.mean_edge_at_nodes() * 1.07 * np.cbrt(6 * np.sqrt(2) * mean_volume))

    def test_computed_target_is_the_size_at_each_node(self):
        out = lrtest.fetch(simple.LocalRemesh(Input=self.source, KeepSize=0))
        original = lrtest.vtk_to_numpy(out.GetPointData().GetArray("OriginalPointId"))
        size = lrtest.vtk_to_numpy(out.GetPointData().GetArray("TargetSize"))
        # (a node a repair moved takes the target where it went, as its other point data)
        kept = lrtest.vtk_to_numpy(out.GetPointData().GetArray("NodeOrigin")) == 0
        np.testing.assert_allclose(size[kept], self.size_at_nodes()[original[kept]], rtol=1e-12)
        self.assertEqual(lrtest.field_tuple(out, "SizeChanges")[0:2].sum(), 0)
        self.assertFalse(np.any(lrtest.cell_array(out, "RepairType") >= 8))

    def test_a_finer_heavily_deformed_mesh_keeps_its_node_count(self):
        # issue 24: with the mean edge as the size, -13.9% (shear) and -12.9% (compress)
        for kind in ("shear", "compress"):
            points, tets = lrtest.meshes.cube_mesh(0.06, kind, lrtest.OUTPUT)
            out = lrtest.fetch(simple.LocalRemesh(Input=lrtest.producer(with_arrays(points, tets))))
            self.assertLess(abs(out.GetNumberOfPoints() - len(points)), 0.1 * len(points), kind)

    def test_options_keep_the_invariants(self):
        for properties in ({"KeepSize": 0}, {"SplitAbove": 1.2, "CollapseBelow": 0.6}, {"MaxIterations": 1},
                           {"Objective": "SF"}, {"MultiFaceRemoval": 0, "MaxRingSize": 5}, {"TryAllRepairs": 1}):
            remeshed = simple.LocalRemesh(Input=self.source, **properties)
            passed, violations, _ = invariants(self.source, remeshed, AllowMovedNodes=1)
            self.assertTrue(passed, (properties, violations))
            self.assertLess(degenerate_count(remeshed), degenerate_count(self.source), properties)

    def test_defaults_are_the_stages(self):
        remesh = simple.LocalRemesh(Input=self.source)
        reconnect, remove = simple.ReconnectDPFlips(Input=self.source), simple.RemoveDegenerateTets(Input=self.source)
        for stage in (reconnect, remove):
            for name in stage.ListProperties():
                if name not in ("Input", "PolishBelow") and name in remesh.ListProperties():
                    self.assertEqual(list(remesh.GetProperty(name)), list(stage.GetProperty(name)), name)
        # the one default of its own: Local Remesh polishes, the paper's removal does not
        self.assertEqual(remesh.GetPropertyValue("PolishBelow"), 0.3)
        self.assertEqual(remove.GetPropertyValue("PolishBelow"), 0.0)
        self.assertEqual(list(remesh.ThresholdSweep), [0.1, 0.2, 0.3, 0.4])

    def test_interfaces_and_their_nodes_stay(self):
        regions = (self.points[self.tets].mean(axis=1)[:, 0] > 0.5).astype(int)
        source = lrtest.producer(with_arrays(self.points, self.tets, regions))
        remeshed = simple.LocalRemesh(Input=source, RegionArray="Material")
        passed, violations, _ = invariants(source, remeshed, RegionArray="Material", AllowMovedNodes=1)
        self.assertTrue(passed, violations)

    def test_non_tet_cells_pass_through(self):
        from vtkmodules.vtkCommonDataModel import VTK_WEDGE
        points, tets = lrtest.meshes.cube_mesh(0.1, "compress", lrtest.OUTPUT)  # (a face at z = 0)
        source = lrtest.producer(with_wedge(points, tets))
        remeshed = simple.LocalRemesh(Input=source)
        out = lrtest.fetch(remeshed)
        self.assertEqual(sum(out.GetCellType(i) == VTK_WEDGE for i in range(out.GetNumberOfCells())), 1)
        self.assertEqual(type_counts(out, "DegenerateTypeCountsAfter")[0], 1)  # NotATet
        passed, violations, _ = invariants(source, remeshed, AllowMovedNodes=1)
        self.assertTrue(passed, violations)

    def test_progress_reaches_paraview(self):
        shown = lrtest.progress_shown(simple.LocalRemesh(Input=lrtest.cube_source(0.05, "shear")))
        self.assertTrue(any(0 < value < 100 for value in shown), shown)
        self.assertEqual(shown, sorted(shown))

    def test_summary_in_the_output_messages(self):
        code = """
import lrtest
from lrtest import simple
points, tets = lrtest.meshes.cube_mesh(0.1, "shear", lrtest.OUTPUT)
out = lrtest.fetch(simple.LocalRemesh(Input=lrtest.producer(lrtest.meshes.to_unstructured_grid(points, tets))))
"""
        status, text = lrtest.run_pvpython(code)
        self.assertEqual(status, 0, text)
        self.assertRegex(text, r"Local Remesh: degenerate tets \d+ -> 0 .*nodes moved / created / deleted")

    def test_bad_input(self):
        from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
        empty = lrtest.fetch(simple.LocalRemesh(Input=lrtest.producer(vtkUnstructuredGrid())))
        self.assertEqual(empty.GetNumberOfCells(), 0)
        code = """
import lrtest, math
from lrtest import simple
from test_compute_quality import mixed_grid
from vtkmodules.vtkCommonCore import vtkDoubleArray
g = mixed_grid()
if "Above" in "PROPS" or "Size" in "PROPS":
    g = lrtest.meshes.to_unstructured_grid(*lrtest.meshes.cube_mesh(0.2, "shear", lrtest.OUTPUT))
BAD
out = lrtest.fetch(simple.LocalRemesh(Input=lrtest.producer(g), PROPS))
print("CELLS", out.GetNumberOfCells())
"""
        cases = [
            ("g.GetPoints().SetPoint(4, math.nan, 0, 0)", "", "NaN or infinite coordinates"),
            ("", "RegionArray='NoSuchArray'", "'NoSuchArray' is not a one-component cell array"),
            ("a = vtkDoubleArray(); a.SetName('H'); a.SetNumberOfValues(g.GetNumberOfPoints()); a.Fill(-1.0); "
             "g.GetPointData().AddArray(a)", "SizeArray='H'", "not a positive number at point 0"),
            ("", "SplitAbove=1.5, CollapseBelow=0.9", "must be at least twice CollapseBelow"),
        ]
        for bad, props, message in cases:
            status, text = lrtest.run_pvpython(code.replace("BAD", bad).replace("PROPS", props))
            self.assertEqual(status, 0, text)
            self.assertIn(message, text)
            self.assertIn("CELLS 0", text)


if __name__ == "__main__":
    unittest.main()
