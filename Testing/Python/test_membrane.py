"""pvpython tests of the membrane case's pieces (Examples/membrane.py): the
gmsh mesh keeps its physical tags, the prescribed motion lands bit for bit,
and the example's own checks catch what they must (Examples.Membrane runs
the whole case)."""
import unittest

import lrtest
import numpy as np
from lrtest import simple  # noqa: F401 (loads the plugin)

import membrane  # (Examples/: lrtest puts it on sys.path)


class MembraneCase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.points, cls.tets, cls.region, cls.membrane, cls.walls = membrane.membrane_mesh(0.3, lrtest.OUTPUT)

    def test_mesh_has_two_regions_and_a_conforming_membrane(self):
        self.assertEqual(set(np.unique(self.region)), {1, 2})
        centroid_y = self.points[self.tets].mean(axis=1)[:, 1]
        self.assertTrue(np.all(centroid_y[self.region == 1] < membrane.HEIGHT))
        self.assertTrue(np.all(centroid_y[self.region == 2] > membrane.HEIGHT))
        np.testing.assert_array_equal(self.points[self.membrane, 1], membrane.HEIGHT)
        # the membrane's triangles are exactly the faces between the two regions
        faces = lrtest.meshes.interface_faces(self.tets, self.region)
        self.assertEqual(len(np.unique(faces)), len(self.membrane))
        np.testing.assert_array_equal(np.unique(faces), self.membrane)
        self.assertTrue(np.all(np.isin(np.unique(self.tets), np.arange(len(self.points)))))

    def test_motion_lands_bit_for_bit(self):
        if not lrtest.pipeline.has_filter("PseudoElasticDeform"):
            self.skipTest("no PseudoElasticDeform in the plugin")
        d = membrane.prescribed_displacement(self.points, self.membrane, self.walls, 0.2)
        self.assertGreater(d[:, 1].max(), 0.15)
        self.assertTrue(np.all(d[self.walls] == 0.0))
        moved, _ = membrane.deform(self.points, self.tets, self.region, d)
        fixed = np.union1d(self.membrane, self.walls)
        np.testing.assert_array_equal(moved[fixed], self.points[fixed] + d[fixed])
        # the lower channel grows, the upper one shrinks
        v = [lrtest.meshes.signed_volumes(moved, self.tets[self.region == r]).sum() for r in (1, 2)]
        v0 = [lrtest.meshes.signed_volumes(self.points, self.tets[self.region == r]).sum() for r in (1, 2)]
        self.assertGreater(v[0], v0[0])
        self.assertLess(v[1], v0[1])

    def test_checks_catch_broken_results(self):
        p, t, r = self.points, self.tets, self.region
        self.assertEqual(membrane.check_regions(p, t, r, p, t, r), [])
        flipped = r.copy()
        flipped[np.nonzero(r == 1)[0][0]] = 2  # one tet moved to the other channel
        self.assertTrue(membrane.check_regions(p, t, r, p, t, flipped))
        moved = p.copy()
        moved[self.membrane[0], 1] = np.nextafter(moved[self.membrane[0], 1], 2.0)  # one ulp
        self.assertIn("a membrane node moved or is new", membrane.check_regions(p, t, r, moved, t, r))
        # a result with renumbered nodes, mapped back by its original ids, passes
        order = np.random.default_rng(1).permutation(len(p))
        inverse = np.argsort(order)
        self.assertEqual(membrane.check_regions(p, t, r, p[order], inverse[t], r, order), [])

    def test_sweep_counts_per_channel_add_up(self):
        run = membrane.reconnect(self.points, self.tets, self.region)  # asserts the sums itself
        for key in ("before", "after"):
            self.assertEqual(len(run[key][1]), 4)
        self.assertEqual(len(run["changes"]["ChangeSize"]), run["edge_hist"].sum() + run["face_hist"].sum())


if __name__ == "__main__":
    unittest.main()
