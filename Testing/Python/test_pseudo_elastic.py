"""pvpython tests of Pseudo-Elastic Deform (§2.4) on the sphere in a duct (the
paper's Fig. 11 case): the sphere's surface moved, the duct walls fixed."""
import unittest

import lrtest
import numpy as np
from lrtest import simple
from test_reconnect import invariants, with_arrays

SIZE = 0.2
SMALL = (0.1, 0.0, 0.0)   # along the duct: nothing inverts
HUGE = (0.0, 0.9, 0.0)    # through the wall: tets must invert


def duct():
    """Undeformed points and tets of the duct, and which nodes are on the
    sphere and on the boundary."""
    points, tets = lrtest.meshes.sphere_in_duct(SIZE, 0.0, lrtest.OUTPUT)
    boundary = np.zeros(len(points), bool)
    boundary[np.unique(lrtest.meshes.boundary_faces(tets))] = True
    distance = np.linalg.norm(points - lrtest.meshes.SPHERE_CENTRE, axis=1)
    sphere = boundary & (distance < lrtest.meshes.SPHERE_RADIUS * 1.01)
    return points, tets, boundary, sphere


def duct_grid(shift, interior=123.0, name="Displacement"):
    from vtkmodules.util.numpy_support import numpy_to_vtk
    points, tets, boundary, sphere = duct()
    grid = with_arrays(points, tets)
    d = np.full((len(points), 3), interior)
    d[boundary] = 0.0
    d[sphere] = shift
    array = numpy_to_vtk(d, deep=True)
    array.SetName(name)
    grid.GetPointData().AddArray(array)
    return grid, points, tets, boundary, sphere, d


def layers_from(tets, start, blocked, layers):
    """Graph distance (mesh edges, through unblocked nodes) from the start nodes, up to `layers`."""
    pairs = tets[:, [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]].reshape(-1, 2)
    pairs = np.concatenate([pairs, pairs[:, ::-1]])
    distance = np.full(start.shape, -1)
    distance[start] = 0
    for layer in range(1, layers + 1):
        frontier = distance[pairs[:, 0]] == layer - 1
        reach = pairs[frontier, 1]
        reach = reach[(distance[reach] < 0) & ~blocked[reach]]
        distance[reach] = layer
    return distance


def points_of(data):
    return lrtest.vtk_to_numpy(data.GetPoints().GetData())


def cell_eas(source):
    """Compute EE/NE Quality's EAS of every cell of a pipeline object."""
    return lrtest.vtk_to_numpy(lrtest.fetch(simple.ComputeEENEQuality(Input=source)).GetCellData().GetArray("EAS"))


class DeformTheDuct(unittest.TestCase):
    """The elastic motion (RelaxBelow 0), and beside it the default, relaxed."""
    @classmethod
    def setUpClass(cls):
        grid, cls.points, cls.tets, cls.boundary, cls.sphere, cls.d = duct_grid(SMALL)
        cls.source = lrtest.producer(grid)
        cls.deform = simple.PseudoElasticDeform(Input=cls.source, DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0)
        cls.out = lrtest.fetch(cls.deform)
        cls.xyz = points_of(cls.out)

    def test_prescribed_nodes_land_exactly_on_x_plus_d(self):
        self.assertEqual(self.out.GetPoints().GetDataType(), 11)  # VTK_DOUBLE
        self.assertGreater(np.count_nonzero(self.sphere), 30)
        b = self.boundary
        self.assertTrue(np.array_equal(self.xyz[b], self.points[b] + self.d[b]))
        self.assertTrue(np.all(self.xyz[self.sphere, 0] != self.points[self.sphere, 0]))

    def test_connectivity_and_every_array_unchanged(self):
        source = self.source.GetClientSideObject().GetOutputDataObject(0)
        conn = lrtest.vtk_to_numpy
        np.testing.assert_array_equal(conn(self.out.GetCells().GetConnectivityArray()),
                                      conn(source.GetCells().GetConnectivityArray()))
        np.testing.assert_array_equal(conn(self.out.GetCellTypesArray()), conn(source.GetCellTypesArray()))
        for name in ("Pressure", "Displacement"):
            np.testing.assert_array_equal(lrtest.point_array(self.out, name), lrtest.point_array(source, name))
        np.testing.assert_array_equal(lrtest.cell_array(self.out, "InputCell"), np.arange(len(self.tets)))
        self.assertEqual(self.out.GetFieldData().GetArray("SolverStep").GetValue(0), 42)

    def test_mesh_displacement_is_what_moved_every_node(self):
        moved = lrtest.point_array(self.out, "MeshDisplacement")
        self.assertEqual(moved.shape, self.points.shape)
        self.assertTrue(np.array_equal(self.xyz, self.points + moved))
        self.assertTrue(np.array_equal(moved[self.boundary], self.d[self.boundary]))
        inside = ~self.boundary
        self.assertTrue(np.all(np.abs(moved[inside]) < 0.11))  # the 123.0 there were ignored
        self.assertGreater(np.count_nonzero(np.linalg.norm(moved[inside], axis=1) > 1e-3), 100)

    def test_field_data(self):
        iterations = lrtest.field_tuple(self.out, "DeformIterations")[0]
        self.assertGreater(iterations, 0)
        self.assertLess(lrtest.field_tuple(self.out, "DeformResidual")[0], 1e-6)  # the default Tolerance
        self.assertGreaterEqual(lrtest.field_tuple(self.out, "DeformSeconds")[0], 0.0)
        self.assertEqual(lrtest.field_tuple(self.out, "DeformSolver")[0], 1)  # CG at this size
        self.assertEqual(lrtest.field_tuple(self.out, "DeformPreconditioner")[0], 1)  # Jacobi at this size
        stages = lrtest.field_tuple(self.out, "DeformStageSeconds")
        self.assertEqual(len(stages), 7)
        self.assertTrue(all(s >= 0 for s in stages))
        self.assertLessEqual(sum(stages), lrtest.field_tuple(self.out, "DeformSeconds")[0])
        np.testing.assert_array_equal(lrtest.field_tuple(self.out, "MotionReach"), [0, 0])  # the whole domain
        self.assertGreater(lrtest.field_tuple(self.out, "RigidNodes")[0], 0)
        np.testing.assert_array_equal(lrtest.field_tuple(self.out, "InvertedTets"), [0, 0])

    def test_relaxation_moves_only_free_nodes_at_tets_the_motion_degraded(self):
        relaxed = simple.PseudoElasticDeform(Input=self.source, DisplacementArray=["POINTS", "Displacement"])
        self.assertEqual(relaxed.RelaxBelow, 0.7)
        out = lrtest.fetch(relaxed)
        moved = np.any(points_of(out) != self.xyz, axis=1)
        self.assertGreater(np.count_nonzero(moved), 0)
        self.assertEqual(lrtest.field_tuple(out, "RelaxedNodes")[1], np.count_nonzero(moved))
        self.assertFalse(np.any(moved & self.boundary))
        distance = layers_from(self.tets, self.sphere, self.boundary, 3)
        to_walls = layers_from(self.tets, self.boundary & ~self.sphere, self.boundary, 3)
        layers = (distance >= 1) & (distance <= 2) & ((to_walls < 0) | (distance < to_walls))
        self.assertFalse(np.any(moved & layers))  # the rigid layers stay rigid
        # every relaxed node is at a tet the elastic motion lowered below 0.7
        before, elastic, after = cell_eas(self.source), cell_eas(self.deform), cell_eas(relaxed)
        degraded = (elastic < 0.7 + 1e-4) & (elastic < before + 1e-4)
        at_degraded = np.zeros(len(self.xyz), bool)
        at_degraded[np.unique(self.tets[degraded])] = True
        self.assertFalse(np.any(moved & ~at_degraded))
        # better on the whole, never worse at the worst, nothing inverted
        self.assertGreater(after.mean(), elastic.mean())
        self.assertGreaterEqual(after.min(), elastic.min() - 1e-9)
        np.testing.assert_array_equal(lrtest.field_tuple(out, "InvertedTets"), [0, 0])
        # every invariant against the elastic motion (same boundary): conforming, volume, arrays
        passed, violations, _ = invariants(self.deform, relaxed, AllowMovedNodes=1)
        self.assertTrue(passed, violations)

    def test_multigrid_gives_the_jacobi_motion(self):
        amg = lrtest.fetch(simple.PseudoElasticDeform(Input=self.source, DisplacementArray=["POINTS", "Displacement"],
                                                      Preconditioner=2, RelaxBelow=0))
        self.assertEqual(lrtest.field_tuple(amg, "DeformPreconditioner")[0], 2)
        self.assertLess(lrtest.field_tuple(amg, "DeformIterations")[0],
                        lrtest.field_tuple(self.out, "DeformIterations")[0] / 2)
        scale = np.abs(lrtest.point_array(self.out, "MeshDisplacement")).max()
        np.testing.assert_allclose(lrtest.point_array(amg, "MeshDisplacement"),
                                   lrtest.point_array(self.out, "MeshDisplacement"), atol=1e-5 * scale)

    def test_motion_reach_holds_the_far_nodes_still(self):
        reached = simple.PseudoElasticDeform(Input=self.source, DisplacementArray=["POINTS", "Displacement"],
                                             MotionReach=0.25)
        out = lrtest.fetch(reached)
        distance, held = lrtest.field_tuple(out, "MotionReach")
        self.assertGreater(held, 0)
        moved = np.any(points_of(out) != self.points, axis=1)
        # the sphere's extent is the diagonal of its nodes' bounding box
        box = self.points[self.sphere]
        self.assertAlmostEqual(distance, 0.25 * np.linalg.norm(box.max(axis=0) - box.min(axis=0)), places=9)
        nearest = np.min(np.linalg.norm(self.points[:, None, :] - box[None, :, :], axis=2), axis=1)
        self.assertFalse(np.any(moved & (nearest > distance)))
        self.assertGreater(np.count_nonzero(moved & ~self.boundary), 0)
        np.testing.assert_array_equal(lrtest.field_tuple(out, "InvertedTets"), [0, 0])
        passed, violations, _ = invariants(self.deform, reached, AllowMovedNodes=1)
        self.assertTrue(passed, violations)

    def test_rigid_layers_move_exactly_with_the_sphere(self):
        moved = lrtest.point_array(self.out, "MeshDisplacement")
        distance = layers_from(self.tets, self.sphere, self.boundary, 3)
        # a layer node is nearer the moving sphere than the fixed walls (so half
        # the layers between them stay free to take up the motion)
        to_walls = layers_from(self.tets, self.boundary & ~self.sphere, self.boundary, 3)
        within = (distance >= 1) & (distance <= 2) & ((to_walls < 0) | (distance < to_walls))
        self.assertEqual(lrtest.field_tuple(self.out, "RigidNodes")[0], np.count_nonzero(within))
        self.assertTrue(np.all(moved[within] == SMALL))
        self.assertTrue(np.array_equal(self.xyz[within], self.points[within] + SMALL))
        third = distance == 3
        self.assertGreater(np.count_nonzero(third), 0)
        self.assertTrue(np.all(np.linalg.norm(moved[third], axis=1) < 0.1))
        # without the layers only the sphere itself moves by the full shift
        out = lrtest.fetch(simple.PseudoElasticDeform(Input=self.source, DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0,
                                                      RigidLayers=0))
        self.assertEqual(lrtest.field_tuple(out, "RigidNodes")[0], 0)
        self.assertFalse(np.any(np.all(lrtest.point_array(out, "MeshDisplacement")[within] == SMALL, axis=1)))

    def test_invariants_hold_against_the_moved_boundary(self):
        # the reference: the input with only its prescribed nodes moved; the result
        # must keep its locked surface bit for bit, stay conforming, invert no
        # tet that was valid there, keep the volume and every array
        from vtkmodules.util.numpy_support import numpy_to_vtk
        grid, points, tets, boundary, sphere, d = duct_grid(SMALL)
        reference = points.copy()
        reference[boundary] += d[boundary]
        grid.GetPoints().SetData(numpy_to_vtk(reference, deep=True))
        passed, violations, check = invariants(lrtest.producer(grid), self.deform, AllowMovedNodes=1)
        self.assertTrue(passed, violations)
        self.assertGreater(lrtest.field_tuple(check, "NodeChanges")[1], 0)

    def test_interior_values_are_ignored(self):
        grid = duct_grid(SMALL, interior=-7.5)[0]
        out = lrtest.fetch(simple.PseudoElasticDeform(Input=lrtest.producer(grid),
                                                      DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0))
        self.assertTrue(np.array_equal(points_of(out), self.xyz))

    def test_solvers_agree_and_warm_start_needs_no_iterations(self):
        direct = lrtest.fetch(simple.PseudoElasticDeform(Input=self.source, DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0,
                                                         Solver="Direct"))
        self.assertEqual(lrtest.field_tuple(direct, "DeformSolver")[0], 2)
        np.testing.assert_allclose(points_of(direct), self.xyz, rtol=0, atol=1e-7)
        from vtkmodules.util.numpy_support import numpy_to_vtk
        grid = duct_grid(SMALL)[0]
        start = numpy_to_vtk(lrtest.point_array(direct, "MeshDisplacement").copy(), deep=True)
        start.SetName("Displacement")
        grid.GetPointData().AddArray(start)
        warm = lrtest.fetch(simple.PseudoElasticDeform(Input=lrtest.producer(grid), DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0,
                                                       Solver="ConjugateGradient", WarmStart=1))
        self.assertLessEqual(lrtest.field_tuple(warm, "DeformIterations")[0], 1)
        self.assertGreater(lrtest.field_tuple(self.out, "DeformIterations")[0], 10)

    def test_stiffening_changes_the_interior_only(self):
        out = lrtest.fetch(simple.PseudoElasticDeform(Input=self.source, DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0,
                                                      StiffeningExponent=1.0, RigidLayers=0))
        plain = lrtest.fetch(simple.PseudoElasticDeform(Input=self.source, DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0,
                                                        RigidLayers=0))
        a, b = points_of(out), points_of(plain)
        self.assertTrue(np.array_equal(a[self.boundary], b[self.boundary]))
        self.assertGreater(np.abs(a - b).max(), 1e-5)

    def test_region_interfaces_are_prescribed(self):
        from vtkmodules.util.numpy_support import numpy_to_vtk
        grid, points, tets, boundary, sphere, d = duct_grid(SMALL)
        regions = (points[tets].mean(axis=1)[:, 0] > 3.0).astype(np.int32)
        material = numpy_to_vtk(regions, deep=True)
        material.SetName("Material")
        grid.GetCellData().AddArray(material)
        d2 = lrtest.vtk_to_numpy(grid.GetPointData().GetArray("Displacement"))
        on = np.zeros((2, len(points)), bool)
        for side in (0, 1):
            on[side][np.unique(tets[regions == side])] = True
        interface = on[0] & on[1] & ~boundary
        d2[interface] = (0.0, 0.0, 0.01)  # prescribed: these values are used
        out = lrtest.fetch(simple.PseudoElasticDeform(Input=lrtest.producer(grid), DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0,
                                                      RegionArray="Material"))
        self.assertGreater(np.count_nonzero(interface), 10)
        self.assertTrue(np.array_equal(points_of(out)[interface], points[interface] + d2[interface]))

    def test_non_tet_cells_and_their_nodes_move_as_prescribed(self):
        from test_reconnect import with_wedge
        from vtkmodules.util.numpy_support import numpy_to_vtk
        from vtkmodules.vtkCommonDataModel import VTK_WEDGE
        points, tets = lrtest.meshes.cube_mesh(0.2, "none", lrtest.OUTPUT)
        grid = with_wedge(points, tets)
        n = grid.GetNumberOfPoints()
        xyz = lrtest.vtk_to_numpy(grid.GetPoints().GetData()).copy()
        d = np.full((n, 3), 55.0)
        d[:, :] = [0.0, 0.0, -0.01] * (xyz[:, 2:3] <= 0.0) + 55.0 * (xyz[:, 2:3] > 0.0)
        d[len(points):] = [0.0, 0.0, -0.01]  # the wedge's own nodes
        boundary = np.zeros(n, bool)
        boundary[np.unique(lrtest.meshes.boundary_faces(tets))] = True
        d[boundary & (xyz[:, 2] > 0.0)] = 0.0
        array = numpy_to_vtk(d, deep=True)
        array.SetName("Displacement")
        grid.GetPointData().AddArray(array)
        out = lrtest.fetch(simple.PseudoElasticDeform(Input=lrtest.producer(grid),
                                                      DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0))
        moved = points_of(out)
        fixed = boundary.copy()
        fixed[len(points):] = True
        self.assertTrue(np.array_equal(moved[fixed], xyz[fixed] + d[fixed]))
        self.assertTrue(np.all(np.abs(moved[~fixed] - xyz[~fixed]) < 0.011))
        self.assertEqual(out.GetCellType(out.GetNumberOfCells() - 1), VTK_WEDGE)
        np.testing.assert_array_equal(lrtest.field_tuple(out, "InvertedTets"), [0, 0])

    def test_progress_reaches_paraview(self):
        # ParaView passes on a few progress steps a second: a solve long enough
        # to see, on a finer cube whose faces all move (a smooth field)
        from vtkmodules.util.numpy_support import numpy_to_vtk
        points, tets = lrtest.meshes.cube_mesh(0.04, "none", lrtest.OUTPUT)
        grid = lrtest.meshes.to_unstructured_grid(points, tets)
        d = np.stack([0.05 * np.sin(3 * points[:, 1]), 0.05 * np.cos(2 * points[:, 2]), 0.02 * points[:, 0]], axis=1)
        array = numpy_to_vtk(d, deep=True)
        array.SetName("Displacement")
        grid.GetPointData().AddArray(array)
        deform = simple.PseudoElasticDeform(Input=lrtest.producer(grid), DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0,
                                            Solver="ConjugateGradient", Tolerance=1e-13, RigidLayers=0)
        shown = lrtest.progress_shown(deform)
        self.assertTrue(any(0 < value < 100 for value in shown), shown)
        self.assertEqual(shown, sorted(shown))
        print("progress cube: %d nodes, %d tets, %g s, %d iterations" % (
            len(points), len(tets), lrtest.field_tuple(lrtest.fetch(deform), "DeformSeconds")[0],
            lrtest.field_tuple(lrtest.fetch(deform), "DeformIterations")[0]))


class BadInput(unittest.TestCase):
    def test_a_huge_shift_inverts_tets_with_a_warning(self):
        code = """
import lrtest, test_pseudo_elastic as t
from lrtest import simple
grid = t.duct_grid(t.HUGE)[0]
out = lrtest.fetch(simple.PseudoElasticDeform(Input=lrtest.producer(grid), DisplacementArray=["POINTS", "Displacement"], RelaxBelow=0))
print("INVERTED", int(lrtest.field_tuple(out, "InvertedTets")[1]))
"""
        status, text = lrtest.run_pvpython(code)
        self.assertEqual(status, 0, text)
        inverted = int(text.split("INVERTED ")[1].split()[0])
        self.assertGreater(inverted, 0, text)
        self.assertIn("%d inverted tets after the motion" % inverted, text)
        self.assertIn("Local Remesh untangles what flips can", text)

    def test_bad_input_is_an_error_and_passes_the_input_through(self):
        code = """
import math
import numpy as np
import lrtest, test_pseudo_elastic as t
from lrtest import simple
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid

def run(name, grid, **properties):
    properties.setdefault("DisplacementArray", ["POINTS", "Displacement"])
    out = lrtest.fetch(simple.PseudoElasticDeform(Input=lrtest.producer(grid), **properties))
    same = np.array_equal(t.points_of(out), lrtest.vtk_to_numpy(grid.GetPoints().GetData()))
    print("CASE", name, "cells", out.GetNumberOfCells() == grid.GetNumberOfCells(), "same", same,
          "moved", out.GetPointData().GetArray("MeshDisplacement") is not None, flush=True)

run("missing", t.duct_grid(t.SMALL)[0], DisplacementArray=["POINTS", "Nope"])
run("onecomponent", t.duct_grid(t.SMALL)[0], DisplacementArray=["POINTS", "Pressure"])
grid, points, tets, boundary, sphere, d = t.duct_grid(t.SMALL)
grid.GetPointData().GetArray("Displacement").SetComponent(int(np.flatnonzero(sphere)[3]), 1, math.nan)
run("nan", grid)
run("notconverged", t.duct_grid(t.SMALL)[0], Solver="ConjugateGradient", MaxIterations=1)
grid = t.duct_grid(t.SMALL)[0]
grid.GetPoints().SetPoint(5, math.nan, 0, 0)
try:
    run("nancoordinates", grid)
except Exception as error:
    print("CASE nancoordinates raised", error)
grid = t.duct_grid(t.SMALL)[0]
grid.GetPointData().RemoveArray("Displacement")
run("unchosen", grid, DisplacementArray=["POINTS", ""])
empty = lrtest.fetch(simple.PseudoElasticDeform(Input=lrtest.producer(vtkUnstructuredGrid())))
print("EMPTY", empty.GetNumberOfCells(), empty.GetNumberOfPoints())
"""
        status, text = lrtest.run_pvpython(code)
        self.assertEqual(status, 0, text)
        for case in ("missing", "onecomponent", "nan", "notconverged", "unchosen"):
            self.assertIn("CASE %s cells True same True moved False" % case, text)
        self.assertIn("The input has no point array 'Nope'", text)
        self.assertIn("DisplacementArray 'Pressure' has 1 component(s); a displacement needs 3", text)
        self.assertIn("prescribed node(s) have NaN or infinite values in DisplacementArray 'Displacement'", text)
        self.assertIn("CG did not converge", text)
        self.assertIn("NaN or infinite coordinates", text)
        self.assertIn("No DisplacementArray chosen", text)
        self.assertIn("EMPTY 0 0", text)
        self.assertGreaterEqual(text.count("the input is passed through unchanged"), 5, text)
        self.assertGreaterEqual(text.count("ERR|"), 5, text)  # ParaView's error lines


if __name__ == "__main__":
    unittest.main()
