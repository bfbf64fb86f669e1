"""pvpython tests of Reconnect (DP Flips), each result checked by Check Mesh Invariants."""
import unittest

import lrtest
import numpy as np
from lrtest import simple


def invariants(before, after, **properties):
    check = simple.CheckMeshInvariants(Input=before, Result=after, **properties)
    data = lrtest.fetch(check)
    fd = data.GetFieldData()
    text = fd.GetAbstractArray("InvariantViolations")
    violations = [text.GetValue(i) for i in range(text.GetNumberOfValues())]
    return fd.GetArray("InvariantsPassed").GetValue(0) == 1, violations, data


def counts(data, name):
    array = data.GetFieldData().GetArray(name)
    return np.array([array.GetTuple(i)[0] for i in range(array.GetNumberOfTuples())])


def with_arrays(points, tets, regions=None):
    """The mesh with a point array, two cell arrays and a field array to carry."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkIntArray
    grid = lrtest.meshes.to_unstructured_grid(points, tets)
    pressure = numpy_to_vtk(points[:, 0] * 2.0 + 1.0, deep=True)
    pressure.SetName("Pressure")
    grid.GetPointData().AddArray(pressure)
    cell_id = numpy_to_vtk(np.arange(len(tets), dtype=np.float64), deep=True)
    cell_id.SetName("InputCell")
    grid.GetCellData().AddArray(cell_id)
    if regions is not None:
        material = numpy_to_vtk(regions.astype(np.int32), deep=True)
        material.SetName("Material")
        grid.GetCellData().AddArray(material)
    tag = vtkIntArray()
    tag.SetName("SolverStep")
    tag.InsertNextValue(42)
    grid.GetFieldData().AddArray(tag)
    return grid


def with_wedge(points, tets):
    """with_arrays' mesh and a wedge glued under its bottom face z = 0."""
    from vtkmodules.vtkCommonDataModel import VTK_WEDGE
    grid = with_arrays(points, tets)
    bottom = [f for f in lrtest.meshes.boundary_faces(tets) if np.all(points[f][:, 2] == 0.0)][0]
    base = grid.GetNumberOfPoints()
    for corner in bottom:
        grid.GetPoints().InsertNextPoint(points[corner] - [0, 0, 0.05])
        grid.GetPointData().GetArray("Pressure").InsertNextValue(0.0)
    grid.InsertNextCell(VTK_WEDGE, 6, [int(bottom[0]), int(bottom[1]), int(bottom[2]), base, base + 1, base + 2])
    grid.GetCellData().GetArray("InputCell").InsertNextValue(-1)
    return grid


class ReconnectDeformedMeshes(unittest.TestCase):
    CASES = [("stretch", None), ("compress", None), ("shear", None), ("sphere", 0.25),
             ("sphere", 0.4)]

    @classmethod
    def setUpClass(cls):
        cls.results = {}
        for kind, shift in cls.CASES:
            if kind == "sphere":
                points, tets = lrtest.meshes.sphere_in_duct(0.2, shift, lrtest.OUTPUT)
            else:
                points, tets = lrtest.meshes.cube_mesh(0.1, kind, lrtest.OUTPUT)
            source = lrtest.producer(with_arrays(points, tets))
            reconnect = simple.ReconnectDPFlips(Input=source)
            cls.results[(kind, shift)] = (source, reconnect, lrtest.fetch(reconnect),
                                          source.GetClientSideObject().GetOutputDataObject(0))

    def test_invariants_hold(self):
        for key, (source, reconnect, _, _) in self.results.items():
            passed, violations, data = invariants(source, reconnect)
            self.assertTrue(passed, "%s: %s" % (key, violations))
            np.testing.assert_array_equal(lrtest.field_tuple(data, "NodeChanges")[1:], [0, 0, 0])

    def test_points_are_the_input_points_bit_for_bit(self):
        for key, (_, _, out, grid) in self.results.items():
            ours = lrtest.vtk_to_numpy(out.GetPoints().GetData())
            theirs = lrtest.vtk_to_numpy(grid.GetPoints().GetData())
            self.assertEqual(ours.tobytes(), theirs.tobytes(), key)
            np.testing.assert_array_equal(lrtest.vtk_to_numpy(out.GetPointData().GetArray("Pressure")),
                                          lrtest.vtk_to_numpy(grid.GetPointData().GetArray("Pressure")))

    def test_quality_rises_and_is_reported(self):
        for key, (_, _, out, grid) in self.results.items():
            before = lrtest.field_tuple(out, "ObjectiveBefore")
            after = lrtest.field_tuple(out, "ObjectiveAfter")
            self.assertGreater(after[0], before[0], key)  # minimum EAS
            self.assertGreater(after[1], before[1], key)  # mean EAS
            below_before = counts(out, "TetsBelowThresholdBefore")
            below_after = counts(out, "TetsBelowThresholdAfter")
            self.assertTrue(np.all(below_after <= below_before), key)
            np.testing.assert_array_equal(counts(out, "SweepThresholds"), [0.1, 0.2, 0.3, 0.4])
            removed = counts(out, "PercentRemovedBelowThreshold")
            np.testing.assert_allclose(removed, 100.0 * (below_before - below_after) / np.maximum(below_before, 1))
            flips = counts(out, "EdgeRemovalsByRingSize").sum() + counts(out, "FaceRemovalsByFaceCount").sum()
            self.assertGreater(flips, 0, key)
            self.assertGreater(lrtest.field_tuple(out, "ReconnectSeconds")[0], 0)
            self.assertEqual(out.GetFieldData().GetArray("SolverStep").GetValue(0), 42)

    def test_the_sphere_case_is_untangled(self):
        out = self.results[("sphere", 0.4)][2]
        inverted = lrtest.field_tuple(out, "InvertedTets")
        self.assertGreater(inverted[0], 0)
        self.assertLess(inverted[1], inverted[0])

    def test_new_tets_inherit_the_data_of_a_nearby_input_tet(self):
        # a new tet inherits from the cavity tet under its centroid, so along a
        # chain of changes from an input tet at most about one edge away
        for key, (_, _, out, grid) in self.results.items():
            parents = lrtest.cell_array(out, "InputCell").astype(np.int64)
            self.assertTrue(np.all((parents >= 0) & (parents < grid.GetNumberOfCells())))
            conn = lrtest.vtk_to_numpy(out.GetCells().GetConnectivityArray()).reshape(-1, 4)
            points = lrtest.vtk_to_numpy(out.GetPoints().GetData())
            grid_conn = lrtest.vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
            edge = np.median(np.linalg.norm(points[grid_conn[:, 0]] - points[grid_conn[:, 1]], axis=1))
            distance = np.linalg.norm(points[conn].mean(axis=1) - points[grid_conn[parents]].mean(axis=1), axis=1)
            self.assertLess(distance.max(), 1.5 * edge, key)


class ReconnectOptions(unittest.TestCase):
    def setUp(self):
        points, tets = lrtest.meshes.cube_mesh(0.1, "compress", lrtest.OUTPUT)
        self.points, self.tets = points, tets
        self.source = lrtest.producer(with_arrays(points, tets))

    def total_flips(self, data):
        return counts(data, "EdgeRemovalsByRingSize").sum() + counts(data, "FaceRemovalsByFaceCount").sum()

    def test_defaults_are_the_papers(self):
        r = simple.ReconnectDPFlips(Input=self.source)
        self.assertEqual(r.Objective, "EAS")
        self.assertEqual(list(r.ThresholdSweep), [0.1, 0.2, 0.3, 0.4])
        self.assertEqual(r.MaxRingSize, 8)
        self.assertEqual(r.MultiFaceRemoval, 1)
        self.assertEqual(r.MinimumImprovement, 0.0)

    def test_progress_reaches_paraview(self):
        # what the GUI's progress bar shows (ParaView passes on a few steps a
        # second, not always the last): steps of the filter's own, rising
        shown = lrtest.progress_shown(simple.ReconnectDPFlips(Input=lrtest.cube_source(0.05, "shear")))
        self.assertTrue(any(0 < value < 100 for value in shown), shown)
        self.assertEqual(shown, sorted(shown))

    def test_every_objective_improves_its_own_minimum(self):
        for objective in ["EAS", "SF", "NSR", "Min sine of dihedral angles"]:
            r = simple.ReconnectDPFlips(Input=self.source, Objective=objective)
            out = lrtest.fetch(r)
            self.assertGreater(lrtest.field_tuple(out, "ObjectiveAfter")[0],
                               lrtest.field_tuple(out, "ObjectiveBefore")[0], objective)
            self.assertTrue(invariants(self.source, r)[0], objective)

    def test_edge_removal_only_with_small_rings(self):
        r = simple.ReconnectDPFlips(Input=self.source, MultiFaceRemoval=0, MaxRingSize=4)
        out = lrtest.fetch(r)
        self.assertEqual(counts(out, "FaceRemovalsByFaceCount").sum(), 0)
        self.assertEqual(counts(out, "EdgeRemovalsByRingSize")[5:].sum(), 0)
        self.assertGreater(counts(out, "EdgeRemovalsByRingSize")[3:5].sum(), 0)

    def test_minimum_improvement_and_sweep(self):
        base = lrtest.fetch(simple.ReconnectDPFlips(Input=self.source))
        fewer = lrtest.fetch(simple.ReconnectDPFlips(Input=self.source, MinimumImprovement=0.2))
        self.assertLess(self.total_flips(fewer), self.total_flips(base))
        short = lrtest.fetch(simple.ReconnectDPFlips(Input=self.source, ThresholdSweep=[0.1]))
        self.assertEqual(len(counts(short, "TetsBelowThresholdAfter")), 1)
        self.assertLess(self.total_flips(short), self.total_flips(base))

    def test_second_run_only_improves(self):
        first = simple.ReconnectDPFlips(Input=self.source)
        second = simple.ReconnectDPFlips(Input=first)
        a, b = lrtest.fetch(first), lrtest.fetch(second)
        self.assertEqual(lrtest.field_tuple(b, "ObjectiveBefore")[0], lrtest.field_tuple(a, "ObjectiveAfter")[0])
        self.assertGreaterEqual(lrtest.field_tuple(b, "ObjectiveAfter")[0], lrtest.field_tuple(b, "ObjectiveBefore")[0])
        self.assertTrue(invariants(self.source, second)[0])

    def test_a_run_on_its_own_output_remembers_it_has_nothing_to_do(self):
        # the sweep's memory (cell array SweepMemory): the second run is the
        # input passed through, with the figures of a run that found nothing
        first = simple.ReconnectDPFlips(Input=self.source)
        second = simple.ReconnectDPFlips(Input=first)
        second.UpdatePipeline()
        a = first.GetClientSideObject().GetOutputDataObject(0)
        b = second.GetClientSideObject().GetOutputDataObject(0)
        self.assertGreater(np.count_nonzero(lrtest.cell_array(a, "SweepMemory")), 0)
        self.assertIs(b.GetCells(), a.GetCells())
        self.assertEqual(self.total_flips(b), 0)
        np.testing.assert_array_equal(counts(b, "TetsBelowThresholdBefore"), counts(a, "TetsBelowThresholdAfter"))
        np.testing.assert_array_equal(counts(b, "TetsBelowThresholdAfter"), counts(a, "TetsBelowThresholdAfter"))
        self.assertEqual(lrtest.field_tuple(b, "ObjectiveBefore")[0], lrtest.field_tuple(a, "ObjectiveAfter")[0])
        # Remove Degenerate Tets keeps it up to date around its repairs: the
        # Reconnect after it has nothing to look at either
        removed = simple.RemoveDegenerateTets(Input=first)
        third = simple.ReconnectDPFlips(Input=removed)
        third.UpdatePipeline()
        self.assertIs(third.GetClientSideObject().GetOutputDataObject(0).GetCells(),
                      removed.GetClientSideObject().GetOutputDataObject(0).GetCells())
        # other options, or moved nodes: a real run again
        other = simple.ReconnectDPFlips(Input=first, MaxRingSize=6)
        other.UpdatePipeline()
        self.assertIsNot(other.GetClientSideObject().GetOutputDataObject(0).GetCells(), a.GetCells())
        moved = simple.Transform(Input=first)
        moved.Transform.Scale = [1.0, 1.0, 1.5]
        again = simple.ReconnectDPFlips(Input=moved)
        self.assertGreater(self.total_flips(lrtest.fetch(again)), 0)

    def test_region_interfaces_stay(self):
        centroid_x = self.points[self.tets].mean(axis=1)[:, 0]
        source = lrtest.producer(with_arrays(self.points, self.tets, (centroid_x > 0.5).astype(int)))
        r = simple.ReconnectDPFlips(Input=source, RegionArray="Material")
        passed, violations, _ = invariants(source, r, RegionArray="Material")
        self.assertTrue(passed, violations)
        # the checker sees it when a stage ignores the interface
        free = simple.ReconnectDPFlips(Input=source)
        passed, violations, _ = invariants(source, free, RegionArray="Material")
        self.assertFalse(passed)
        self.assertTrue(any("interface" in v for v in violations), violations)

    def test_bad_input(self):
        from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
        empty = lrtest.fetch(simple.ReconnectDPFlips(Input=lrtest.producer(vtkUnstructuredGrid())))
        self.assertEqual(empty.GetNumberOfCells(), 0)
        code = """
import lrtest, math
from lrtest import simple
from test_compute_quality import mixed_grid
g = mixed_grid()
g.GetPoints().SetPoint(4, math.nan, 0, 0)
out = lrtest.fetch(simple.ReconnectDPFlips(Input=lrtest.producer(g), RegionArray="NoSuchArray"))
print("CELLS", out.GetNumberOfCells())
"""
        status, text = lrtest.run_pvpython(code)
        self.assertEqual(status, 0, text)
        self.assertIn("NaN or infinite coordinates", text)
        code = code.replace('g.GetPoints().SetPoint(4, math.nan, 0, 0)', '')
        status, text = lrtest.run_pvpython(code)
        self.assertEqual(status, 0, text)
        self.assertIn("'NoSuchArray' is not a one-component cell array", text)

    def test_stdthread_gives_the_sequential_result(self):
        results = lrtest.results_per_backend(self, "reconnect", """
points, tets = lrtest.meshes.cube_mesh(0.1, "shear", lrtest.OUTPUT)
grid = lrtest.meshes.to_unstructured_grid(points, tets)
out = lrtest.fetch(simple.ReconnectDPFlips(Input=lrtest.producer(grid)))
result = lrtest.vtk_to_numpy(out.GetCells().GetConnectivityArray())""")
        np.testing.assert_array_equal(results["Sequential"], results["STDThread"])

    def test_non_tet_cells_pass_through_and_lock_their_faces(self):
        from vtkmodules.vtkCommonDataModel import VTK_TETRA, VTK_WEDGE
        grid = with_wedge(self.points, self.tets)
        source = lrtest.producer(grid)
        r = simple.ReconnectDPFlips(Input=source)
        out = lrtest.fetch(r)
        types = np.array([out.GetCellType(i) for i in range(out.GetNumberOfCells())])
        self.assertEqual(np.count_nonzero(types == VTK_WEDGE), 1)
        self.assertEqual(np.count_nonzero(types != VTK_TETRA), 1)
        passed, violations, _ = invariants(source, r)
        self.assertTrue(passed, violations)


if __name__ == "__main__":
    unittest.main()
