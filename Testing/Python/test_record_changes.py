"""pvpython test of Reconnect (DP Flips)' RecordChanges: one record per change,
matching the flip histograms, each raising its cavity's minimum."""
import unittest

import lrtest
import numpy as np
from lrtest import simple


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    return None if array is None else np.array([array.GetTuple(i)[0] for i in range(array.GetNumberOfTuples())])


class RecordChanges(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.source = lrtest.cube_source(0.1, "shear")

    def check(self, **properties):
        data = lrtest.fetch(simple.ReconnectDPFlips(Input=self.source, RecordChanges=1, **properties))
        operation, size = field(data, "ChangeOperation"), field(data, "ChangeSize")
        before, after = field(data, "ChangeQualityBefore"), field(data, "ChangeQualityAfter")
        edges, faces = field(data, "EdgeRemovalsByRingSize"), field(data, "FaceRemovalsByFaceCount")
        for array in (operation, size, before, after):
            self.assertIsNotNone(array)
            self.assertEqual(len(array), edges.sum() + faces.sum())
        self.assertGreater(len(size), 0)
        self.assertTrue(set(operation) <= {0, 1})
        np.testing.assert_array_equal(np.bincount(size[operation == 0].astype(int), minlength=len(edges)), edges)
        np.testing.assert_array_equal(np.bincount(size[operation == 1].astype(int), minlength=len(faces)), faces)
        self.assertTrue(np.all(after > before))
        self.assertGreaterEqual(after.min(), field(data, "ObjectiveBefore")[0])
        return operation, size, before, after

    def test_records_match_the_histograms(self):
        operation, _, _, _ = self.check()
        self.assertGreater(np.count_nonzero(operation == 0), 0)
        self.assertGreater(np.count_nonzero(operation == 1), 0)

    def test_edge_removal_only(self):
        operation, size, _, _ = self.check(MultiFaceRemoval=0, MaxRingSize=5)
        self.assertTrue(np.all(operation == 0))
        self.assertTrue(np.all((size >= 3) & (size <= 5)))

    def test_minimum_improvement_is_honoured(self):
        _, _, before, after = self.check(MinimumImprovement=0.2)
        self.assertTrue(np.all(after > before + 0.2))

    def test_off_by_default(self):
        data = lrtest.fetch(simple.ReconnectDPFlips(Input=self.source))
        for name in ("ChangeOperation", "ChangeSize", "ChangeQualityBefore", "ChangeQualityAfter"):
            self.assertIsNone(data.GetFieldData().GetArray(name))


if __name__ == "__main__":
    unittest.main()
