"""pvpython tests of Remove Degenerate Tets, each result checked by Check Mesh Invariants."""
import unittest

import lrtest
import numpy as np
from lrtest import simple
from test_reconnect import counts, invariants, with_arrays, with_wedge


def degenerate_count(proxy, interior_only=False):
    """Tets of Type I-IV; with interior_only, those with a node off the boundary
    (the ones the paper's claim says are all removed)."""
    quality = lrtest.fetch(simple.ComputeEENEQuality(Input=proxy))
    types = lrtest.cell_array(quality, "DegenerateType")
    degenerate = (types >= 1) & (types <= 4)
    if interior_only:
        conn = lrtest.tets_of(quality)
        on_boundary = lrtest.meshes.boundary_node_mask(conn, quality.GetNumberOfPoints())
        degenerate &= ~np.all(on_boundary[conn], axis=1)
    return int(np.count_nonzero(degenerate))


class RemoveOnDeformedMeshes(unittest.TestCase):
    CASES = ["compress", "stretch", "shear"]

    @classmethod
    def setUpClass(cls):
        cls.results = {}
        for kind in cls.CASES:
            points, tets = lrtest.meshes.cube_mesh(0.1, kind, lrtest.OUTPUT)
            source = lrtest.producer(with_arrays(points, tets))
            reconnected = simple.ReconnectDPFlips(Input=source)
            removed = simple.RemoveDegenerateTets(Input=reconnected)
            cls.results[kind] = (source, reconnected, removed, lrtest.fetch(removed), points)

    def test_every_invariant_holds(self):
        for kind, (source, _, removed, _, _) in self.results.items():
            passed, violations, check = invariants(source, removed, AllowMovedNodes=1)
            self.assertTrue(passed, (kind, violations))

    def test_degenerate_tets_are_removed(self):
        for kind, (_, reconnected, removed, out, _) in self.results.items():
            before, after = degenerate_count(reconnected), degenerate_count(removed)
            self.assertLess(after, before, kind)
            self.assertEqual(degenerate_count(removed, interior_only=True), 0, kind)
            found, repaired, left = (counts(out, n) for n in ("DegenerateFound", "DegenerateRepaired", "DegenerateLeft"))
            self.assertEqual(int(found.sum()), before, kind)
            self.assertEqual(int(left.sum()), after, kind)
            self.assertGreater(repaired.sum(), 0, kind)
            reasons = sum(counts(out, n) for n in ("LeftNotTried", "LeftNoRepairApplies", "LeftLocked",
                                                     "LeftNotConforming", "LeftWouldInvert", "LeftWouldLowerQuality",
                                                     "LeftBoundedBySurface"))
            np.testing.assert_array_equal(reasons, left)
            minimum = lrtest.field_tuple(out, "ObjectiveMinimum")
            self.assertGreaterEqual(minimum[1], minimum[0], kind)

    def test_a_mesh_with_no_degenerate_tet_passes_through(self):
        clean = [kind for kind, result in self.results.items() if degenerate_count(result[2]) == 0]
        self.assertTrue(clean)  # (where some are left it is a real run again)
        for kind in clean:
            _, _, removed, out, _ = self.results[kind]
            again = simple.RemoveDegenerateTets(Input=removed)
            again.UpdatePipeline()
            data = again.GetClientSideObject().GetOutputDataObject(0)
            self.assertIs(data.GetCells(), removed.GetClientSideObject().GetOutputDataObject(0).GetCells(), kind)
            self.assertTrue(invariants(removed, again)[0], kind)
            self.assertFalse(lrtest.point_array(data, "NodeOrigin").any(), kind)
            np.testing.assert_array_equal(lrtest.point_array(data, "OriginalPointId"), np.arange(data.GetNumberOfPoints()))
            self.assertFalse(lrtest.cell_array(data, "RepairType").any(), kind)
            self.assertEqual(counts(data, "DegenerateFound").sum(), 0, kind)
            minimum = lrtest.field_tuple(data, "ObjectiveMinimum")
            self.assertEqual(minimum[0], minimum[1], kind)
            self.assertEqual(minimum[0], lrtest.field_tuple(out, "ObjectiveMinimum")[1], kind)

    def test_nodes_are_reported_and_kept_nodes_are_bit_identical(self):
        for kind, (_, _, _, out, points) in self.results.items():
            origin = lrtest.vtk_to_numpy(out.GetPointData().GetArray("NodeOrigin"))
            original = lrtest.vtk_to_numpy(out.GetPointData().GetArray("OriginalPointId"))
            xyz = lrtest.vtk_to_numpy(out.GetPoints().GetData())
            kept = origin == 0
            np.testing.assert_array_equal(xyz[kept], points[original[kept]])
            self.assertTrue(np.all(original[origin == 1] == -1))
            moved, created, deleted = lrtest.field_tuple(out, "NodeChanges")
            self.assertEqual(created, np.count_nonzero(origin == 1), kind)
            self.assertEqual(moved, np.count_nonzero(origin == 2), kind)
            self.assertEqual(len(points) - deleted, np.count_nonzero(original >= 0), kind)
            self.assertGreater(moved + created + deleted, 0, kind)
            self.assertLess(moved + created + deleted, 0.05 * len(points), kind)  # the aim: under 5%
            shift = np.linalg.norm(xyz[origin == 2] - points[original[origin == 2]], axis=1)
            self.assertAlmostEqual(lrtest.field_tuple(out, "LargestNodeDisplacement")[0],
                                   shift.max() if len(shift) else 0.0, places=12)

    def test_every_array_is_carried_and_a_linear_field_stays_exact(self):
        for kind, (_, _, _, out, _) in self.results.items():
            xyz = lrtest.vtk_to_numpy(out.GetPoints().GetData())
            pressure = lrtest.vtk_to_numpy(out.GetPointData().GetArray("Pressure"))
            np.testing.assert_allclose(pressure, 2.0 * xyz[:, 0] + 1.0, rtol=0, atol=1e-12, err_msg=kind)
            self.assertIsNotNone(out.GetCellData().GetArray("InputCell"))
            self.assertEqual(out.GetFieldData().GetArray("SolverStep").GetValue(0), 42)
            repair = lrtest.cell_array(out, "RepairType")
            self.assertTrue(np.all((repair >= 0) & (repair <= 7)))  # 5 moved, 6 inserted, 7 reconnected
            self.assertTrue(np.any((repair >= 1) & (repair <= 4)), kind)
            self.assertEqual(counts(out, "RepairsByMethod").sum(), counts(out, "DegenerateRepaired").sum())
        # the linear field above covers nodes placed by optimisation too (data from 4 weighted nodes)
        self.assertGreater(sum(counts(out, "RepairsByMethod")[5] for _, _, _, out, _ in self.results.values()), 0)


class RemoveOptions(unittest.TestCase):
    def setUp(self):
        points, tets = lrtest.meshes.cube_mesh(0.1, "shear", lrtest.OUTPUT)
        self.points = points
        self.source = lrtest.producer(with_arrays(points, tets))

    def test_options_keep_the_invariants(self):
        for properties in ({"TryAllRepairs": 1}, {"TypeIBreakPoint": "Nearest"}, {"ReconnectBetweenPasses": 0},
                           {"MaxPasses": 1}, {"Objective": "SF"}, {"ReconnectEachRepair": 0}):
            removed = simple.RemoveDegenerateTets(Input=self.source, **properties)
            passed, violations, _ = invariants(self.source, removed, AllowMovedNodes=1)
            self.assertTrue(passed, (properties, violations))
            self.assertLess(degenerate_count(removed), degenerate_count(self.source), properties)

    def test_progress_reaches_paraview(self):
        # what the GUI's progress bar shows (ParaView passes on a few steps a
        # second, not always the last): steps of the filter's own, rising
        shown = lrtest.progress_shown(simple.RemoveDegenerateTets(Input=lrtest.cube_source(0.05, "shear")))
        self.assertTrue(any(0 < value < 100 for value in shown), shown)
        self.assertEqual(shown, sorted(shown))

    def test_tangled_input_keeps_the_invariants(self):
        # the sphere in a duct moved so far that tets invert: none may be made worse
        for shift in (0.25, 0.4):
            points, tets = lrtest.meshes.sphere_in_duct(0.2, shift, lrtest.OUTPUT)
            source = lrtest.producer(with_arrays(points, tets))
            for stage in (source, simple.ReconnectDPFlips(Input=source)):
                removed = simple.RemoveDegenerateTets(Input=stage)
                passed, violations, _ = invariants(source, removed, AllowMovedNodes=1)
                self.assertTrue(passed, (shift, violations))
            self.assertEqual(degenerate_count(removed, interior_only=True), 0, shift)  # after Reconnect

    def test_without_reconnection_no_tet_is_made_by_it(self):
        out = lrtest.fetch(simple.RemoveDegenerateTets(Input=self.source, ReconnectBetweenPasses=0))
        self.assertFalse(np.any(lrtest.cell_array(out, "RepairType") == 7))
        self.assertEqual(lrtest.field_tuple(out, "RemovalPasses")[1], 0)

    def test_interfaces_and_their_nodes_stay(self):
        from test_reconnect import with_arrays as arrays
        points, tets = lrtest.meshes.cube_mesh(0.1, "shear", lrtest.OUTPUT)
        regions = (points[tets].mean(axis=1)[:, 0] > 0.5).astype(int)
        source = lrtest.producer(arrays(points, tets, regions))
        removed = simple.RemoveDegenerateTets(Input=source, RegionArray="Material")
        passed, violations, _ = invariants(source, removed, RegionArray="Material", AllowMovedNodes=1)
        self.assertTrue(passed, violations)

    def test_non_tet_cells_pass_through_with_their_points(self):
        from vtkmodules.vtkCommonDataModel import VTK_WEDGE
        points, tets = lrtest.meshes.cube_mesh(0.1, "compress", lrtest.OUTPUT)
        grid = with_wedge(points, tets)
        source = lrtest.producer(grid)
        removed = simple.RemoveDegenerateTets(Input=simple.ReconnectDPFlips(Input=source))
        out = lrtest.fetch(removed)
        self.assertGreater(lrtest.field_tuple(out, "NodeChanges")[2], 0)  # nodes deleted: ids shift
        wedges = [i for i in range(out.GetNumberOfCells()) if out.GetCellType(i) == VTK_WEDGE]
        self.assertEqual(len(wedges), 1)
        ids = out.GetCell(wedges[0]).GetPointIds()
        corners = [out.GetPoint(ids.GetId(k)) for k in range(6)]
        wedge_in = grid.GetCell(grid.GetNumberOfCells() - 1).GetPointIds()
        np.testing.assert_array_equal(corners, [grid.GetPoint(wedge_in.GetId(k)) for k in range(6)])
        passed, violations, _ = invariants(source, removed, AllowMovedNodes=1)
        self.assertTrue(passed, violations)

    def test_bad_input(self):
        from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
        empty = lrtest.fetch(simple.RemoveDegenerateTets(Input=lrtest.producer(vtkUnstructuredGrid())))
        self.assertEqual(empty.GetNumberOfCells(), 0)
        code = """
import lrtest, math
from lrtest import simple
from test_compute_quality import mixed_grid
g = mixed_grid()
g.GetPoints().SetPoint(4, math.nan, 0, 0)
out = lrtest.fetch(simple.RemoveDegenerateTets(Input=lrtest.producer(g)))
print("CELLS", out.GetNumberOfCells())
"""
        status, text = lrtest.run_pvpython(code)
        self.assertEqual(status, 0, text)
        self.assertIn("NaN or infinite coordinates", text)
        self.assertIn("CELLS 0", text)


def pushed_through(points, tets, pushes):
    """The mesh with `pushes` interior nodes each pushed through the face opposite it
    in one of its tets (1.4 times its distance to the face's centroid): inverted tets."""
    on_boundary = lrtest.meshes.boundary_node_mask(tets, len(points))
    moved = points.copy()
    interior = np.flatnonzero(~on_boundary)
    for v in interior[np.linspace(0, len(interior) - 1, pushes).astype(int)]:
        tet = tets[np.flatnonzero((tets == v).any(axis=1))[0]]
        centre = points[tet[tet != v]].mean(axis=0)
        moved[v] = points[v] + 1.4 * (centre - points[v])
    return moved


def inverted(points, tets):
    p = points[tets]
    return int(np.count_nonzero(np.einsum("ij,ij->i", p[:, 1] - p[:, 0],
                                          np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0])) <= 0))


class UntangleInvertedTets(unittest.TestCase):
    """Nodes pushed through a face (what a large motion does): Remove Degenerate
    Tets and Local Remesh leave no inverted tet, say so in their field data, and
    keep every invariant."""

    def test_pushed_nodes_are_untangled(self):
        points, tets = lrtest.meshes.cube_mesh(0.1, "none", lrtest.OUTPUT)
        moved = pushed_through(points, tets, 12)
        self.assertGreater(inverted(moved, tets), 0)
        source = lrtest.producer(with_arrays(moved, tets))
        for stage in (simple.RemoveDegenerateTets, simple.LocalRemesh):
            out_proxy = stage(Input=source)
            out = lrtest.fetch(out_proxy)
            name = out_proxy.GetXMLLabel()
            self.assertEqual(lrtest.field_tuple(out, "InvertedTets")[0], inverted(moved, tets), name)
            self.assertEqual(lrtest.field_tuple(out, "InvertedTets")[1], 0, name)
            self.assertGreater(lrtest.field_tuple(out, "Untangled")[0], 0, name)
            self.assertEqual(sum(lrtest.field_tuple(out, "InvertedLeft")), 0, name)
            result = lrtest.vtk_to_numpy(out.GetPoints().GetData()).astype(float)
            conn = lrtest.vtk_to_numpy(out.GetCells().GetConnectivityArray()).reshape(-1, 4)
            self.assertEqual(inverted(result, conn), 0, name)
            passed, violations, _ = invariants(source, out_proxy, AllowMovedNodes=1)
            self.assertTrue(passed, (name, violations))


if __name__ == "__main__":
    unittest.main()
