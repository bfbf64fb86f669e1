"""pvpython test of a long moving-mesh loop (Examples/oscillating.py): the sphere
oscillating along the duct at a small size (edge 0.3: 3,492 tets), 10 periods
of 20 steps, every step Pseudo-Elastic Deform then Local Remesh; and a fast
one, 4 periods of 6 steps (up to 3.5 edges a step), every step Local Remesh with
the motion inside in automatic parts. At every step after Local Remesh: no
inverted tet (by the filter and by signed volumes), no Type I-IV tet with an
interior node, and the node count within 15% of the start (this coarse mesh
gains about 1% a period, a drift issue 21 names; the 20k-tet bench stays
within 4%: bench/RESULTS-long.md). Nothing here is timed."""
import unittest

import lrtest
import numpy as np

import oscillating  # (Examples/: lrtest puts it on sys.path)

meshes = lrtest.meshes
SIZE, PERIODS, STEPS, AMPLITUDE = 0.3, 10, 20, 4.0  # amplitude 1.2 (4 edges), 0.5 clear of inlet and outlet


class LoopChecks:
    """The checks of a loop's records (PERIODS, STEPS: the loop's)."""
    PERIODS, STEPS = PERIODS, STEPS

    def failing(self, bad):
        """Fails when a step is in bad: [(step, what)], naming the first ones."""
        if bad:
            self.fail("%d of %d steps; the first: %s" % (len(bad), len(self.records) - 1, bad[:10]))

    def test_every_step_ran_and_the_sphere_came_back(self):
        self.assertEqual(len(self.records), self.PERIODS * self.STEPS + 1)
        self.assertAlmostEqual(self.records[-1]["centre_x"], oscillating.CENTRE_X, delta=1e-12)

    def test_no_inverted_tet_after_local_remesh(self):
        self.failing([(r["step"], "%d inverted (signed volumes: %d)" % (r["remesh"]["inverted"],
                                                                       r["remesh"]["inverted_volume"]))
                      for r in self.records[1:] if r["remesh"]["inverted"] or r["remesh"]["inverted_volume"]])

    def test_no_degenerate_tet_with_an_interior_node(self):
        self.failing([(r["step"], r["remesh"]["degenerate_interior"]) for r in self.records[1:]
                      if r["remesh"]["degenerate_interior"]])

    def test_node_count_within_fifteen_percent(self):
        self.failing([(r["step"], r["remesh"]["nodes"]) for r in self.records[1:]
                      if abs(r["remesh"]["nodes"] - self.start) > 0.15 * self.start])



class LongOscillatingLoop(LoopChecks, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.records = list(oscillating.oscillate(SIZE, PERIODS, STEPS, AMPLITUDE, lrtest.OUTPUT, compare=False))
        cls.start = cls.records[0]["remesh"]["nodes"]

    def test_the_counts_see_an_inverted_tet(self):
        # The checks above can fail: one tet turned inside out (two nodes
        # swapped) is counted by the filter and by the signed volumes.
        points, tets = meshes.sphere_duct_mesh(SIZE, oscillating.CENTRE_X, lrtest.OUTPUT)
        tets = tets.copy()
        tets[0, [0, 1]] = tets[0, [1, 0]]
        f = oscillating.figures(meshes.to_unstructured_grid(points, tets))
        self.assertEqual((f["inverted"], f["inverted_volume"]), (1, 1))
        self.assertNotEqual(oscillating.invalid(dict(remesh=f)), "")


class FastLoopWithTheMotionInside(LoopChecks, unittest.TestCase):
    PERIODS, STEPS = 4, 6  # steps of up to 1.04 (3.5 edges)

    @classmethod
    def setUpClass(cls):
        cls.records = list(oscillating.oscillate(SIZE, cls.PERIODS, cls.STEPS, AMPLITUDE, lrtest.OUTPUT,
                                                 compare=False, substeps=0))
        cls.start = cls.records[0]["remesh"]["nodes"]

    def test_the_parts_were_needed(self):
        parts = [r["remesh"]["parts"] for r in self.records[1:]]
        self.assertGreater(max(parts), 1, parts)
        self.assertTrue(all(r["remesh"]["inverted_after_deform"] == 0 for r in self.records[1:]))


if __name__ == "__main__":
    unittest.main()
