"""pvpython test of the moving mesh (the paper's Fig. 11 loop, Examples/sphere_duct.py):
a sphere in a duct moved in several steps, each by Pseudo-Elastic Deform then
Local Remesh. After every step: no inverted tet, no degenerate tet with an
interior node, every boundary node exactly where it was prescribed (bit for bit),
node count within 10% of the start, Check Mesh Invariants on the Local Remesh step."""
import unittest

import lrtest
import numpy as np
from lrtest import simple

import sphere_duct  # (Examples/: lrtest puts it on sys.path)

meshes = lrtest.meshes
SIZE, STEPS, TRAVEL = 0.3, 8, 2.4  # the demo: 0.18 per step = 0.3 diameters = 0.6 edge lengths


class SphereDuctLoop(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.loop = sphere_duct.SphereDuctLoop(SIZE, STEPS, TRAVEL, lrtest.OUTPUT)
        points, tets = meshes.grid_arrays(cls.loop.original)
        cls.start_nodes = len(points)
        boundary = meshes.boundary_node_mask(tets, len(points))
        sphere = meshes.sphere_node_mask(points, boundary, meshes.SPHERE_CENTRE)
        cls.sphere_roots = np.flatnonzero(sphere)
        cls.wall_roots = np.flatnonzero(boundary & ~sphere)
        # Where every original node must be: the sphere's move, as the filter makes
        # it (x + d, each step, in double precision); the duct's walls stay.
        expected = points.copy()
        cls.steps = []
        for _ in range(STEPS):
            result = cls.loop.advance()
            displacement = lrtest.point_array(result["input"], "Displacement")
            on_sphere = np.flatnonzero(result["sphere"])
            roots = result["previous_root"][on_sphere]
            expected[roots] = expected[roots] + displacement[on_sphere]
            before = meshes.grid_arrays(result["input"])[0][on_sphere]
            after = meshes.grid_arrays(result["deformed"])[0][on_sphere]
            deform_error = np.abs(after - (before + displacement[on_sphere])).max()
            quality, figures = sphere_duct.quality(result["remeshed"])
            passed, violations = cls.loop.check(result)
            cls.steps.append(dict(result=result, quality=quality, figures=figures, expected=expected.copy(),
                                  sphere_roots=np.sort(roots), passed=passed, violations=violations,
                                  root=cls.loop.root.copy(), deform_error=deform_error))
            result["input"] = None  # keep only what the tests read
        cls.still, _ = cls.loop.without_remeshing()
        cls.still_figures = sphere_duct.quality(cls.still)[1]

    def test_no_inverted_and_no_interior_degenerate_tet(self):
        for k, step in enumerate(self.steps, 1):
            f = step["figures"]
            self.assertEqual(f["inverted"], 0, "step %d" % k)
            self.assertEqual(f["degenerate_interior"], 0, "step %d: %s" % (k, f["counts"]))

    def test_sphere_nodes_are_the_same_nodes_each_step(self):
        for k, step in enumerate(self.steps, 1):
            np.testing.assert_array_equal(step["sphere_roots"], self.sphere_roots, "step %d" % k)

    def boundary_errors(self, step, points, tets):
        """What is wrong with the boundary nodes of a step's result (points, tets):
        created, lost, or not bit for bit where prescribed."""
        root = step["root"]
        boundary = meshes.boundary_node_mask(tets, len(points))
        if not np.all(root[boundary] >= 0):
            return ["a boundary node was created"]
        if not np.array_equal(np.sort(root[boundary]), np.sort(np.concatenate([self.sphere_roots, self.wall_roots]))):
            return ["the boundary nodes changed"]
        where = np.full(self.start_nodes, -1)
        where[root[root >= 0]] = np.flatnonzero(root >= 0)
        errors = []
        for name, roots in (("sphere", self.sphere_roots), ("wall", self.wall_roots)):
            got, want = points[where[roots]], step["expected"][roots]
            if not np.array_equal(got, want):
                errors.append("%s nodes off by up to %g" % (name, np.abs(got - want).max()))
        return errors

    def test_boundary_nodes_exactly_where_prescribed(self):
        for k, step in enumerate(self.steps, 1):
            points, tets = meshes.grid_arrays(step["result"]["remeshed"])
            self.assertEqual(self.boundary_errors(step, points, tets), [], "step %d" % k)

    def test_the_boundary_check_sees_one_ulp(self):
        # The check above can fail: one sphere node moved by one ulp, or the
        # step's shift added once more than prescribed, is caught.
        step = self.steps[-1]
        points, tets = meshes.grid_arrays(step["result"]["remeshed"])
        where = np.flatnonzero(step["root"] == self.sphere_roots[0])[0]
        nudged = points.copy()
        nudged[where, 1] = np.nextafter(nudged[where, 1], np.inf)
        self.assertEqual(self.boundary_errors(step, nudged, tets), ["sphere nodes off by up to %g" % (
            nudged[where, 1] - points[where, 1])])
        shifted = points.copy()
        on_sphere = np.isin(step["root"], self.sphere_roots)
        shifted[on_sphere, 0] += self.loop.shift[0]
        self.assertEqual(len(self.boundary_errors(step, shifted, tets)), 1)

    def test_deform_moves_the_sphere_by_the_prescribed_shift(self):
        for k, step in enumerate(self.steps, 1):
            # Pseudo-Elastic Deform's output: sphere nodes at x + d exactly, and the
            # displacement it reports there is the prescribed one (to rounding).
            self.assertEqual(step["deform_error"], 0.0, "step %d" % k)
            moved = lrtest.point_array(step["result"]["deformed"], "MeshDisplacement")
            sphere = step["result"]["sphere"]
            shift = np.array([TRAVEL * sphere_duct.DIAMETER / STEPS, 0.0, 0.0])
            np.testing.assert_allclose(moved[sphere], np.tile(shift, (np.count_nonzero(sphere), 1)),
                                       rtol=0, atol=1e-12, err_msg="step %d" % k)

    def test_node_count_within_ten_percent(self):
        for k, step in enumerate(self.steps, 1):
            nodes = step["figures"]["nodes"]
            self.assertLessEqual(abs(nodes - self.start_nodes), 0.1 * self.start_nodes, "step %d" % k)

    def test_invariants_of_each_local_remesh_step(self):
        for k, step in enumerate(self.steps, 1):
            self.assertTrue(step["passed"], "step %d: %s" % (k, step["violations"]))

    def test_arrays_and_field_data(self):
        for k, step in enumerate(self.steps, 1):
            grid = step["result"]["remeshed"]
            origin = lrtest.point_array(grid, "NodeOrigin")
            original = lrtest.point_array(grid, "OriginalPointId")
            np.testing.assert_array_equal(origin == 1, original < 0, "step %d" % k)
            self.assertEqual(len(lrtest.point_array(grid, "TargetSize")), grid.GetNumberOfPoints())
            for name in ("Displacement", "MeshDisplacement"):
                lrtest.point_array(grid, name)
            after = lrtest.field_tuple(grid, "DegenerateTypeCountsAfter")
            counts = step["figures"]["counts"]
            self.assertEqual(list(counts), ["NotATet", "Fine", "TypeI", "TypeII", "TypeIII", "TypeIV", "Inverted"])
            np.testing.assert_array_equal(after, list(counts.values()), "step %d" % k)
            changes = lrtest.field_tuple(grid, "NodeChanges")
            self.assertEqual(changes[1], np.count_nonzero(origin == 1), "step %d: created" % k)
            self.assertEqual(changes[0], np.count_nonzero(origin == 2), "step %d: moved" % k)

    def test_without_remeshing_the_mesh_degrades(self):
        # The case is hard: the same motion by Pseudo-Elastic Deform alone leaves
        # degenerate or inverted tets, and a lower minimum dihedral angle.
        last = self.steps[-1]["figures"]
        # (so the validity measures above can fail: here they see the tets).
        self.assertGreater(self.still_figures["degenerate_interior"], 0)
        self.assertGreater(self.still_figures["inverted"], 0)
        self.assertLess(self.still_figures["min_dihedral"], last["min_dihedral"])


class WarmStart(unittest.TestCase):
    """The loop's warm start: CG starts from the last step's MeshDisplacement
    (carried through Local Remesh) and gets the cold start's motion in fewer
    iterations."""

    def test_the_last_steps_motion_starts_the_solve(self):
        runs = {}
        for warm in (0, 1):
            loop = sphere_duct.SphereDuctLoop(SIZE, STEPS, TRAVEL, lrtest.OUTPUT,
                                              deform_properties=dict(RigidLayers=2, WarmStart=warm))
            loop.advance()
            start, _ = loop.displaced(loop.current, loop.centre, loop.shift)
            interior = ~meshes.boundary_node_mask(meshes.grid_arrays(start)[1], start.GetNumberOfPoints())
            given = lrtest.point_array(start, "Displacement")[interior]
            carried = lrtest.point_array(loop.current, "MeshDisplacement")[interior]
            if warm:
                np.testing.assert_array_equal(given, carried)  # the free nodes' start
            else:
                self.assertFalse(np.any(given))
            deformed, _ = loop.deform(start)
            runs[warm] = (lrtest.pipeline.field(deformed, "DeformIterations")[0],
                          lrtest.point_array(deformed, "MeshDisplacement"))
        self.assertLess(runs[1][0], runs[0][0])
        scale = np.abs(runs[0][1]).max()
        np.testing.assert_allclose(runs[1][1], runs[0][1], atol=1e-4 * scale)


if __name__ == "__main__":
    unittest.main()
