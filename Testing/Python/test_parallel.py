"""The stages in ParaView's distributed engine: two ranks of pvbatch, each with
its piece of a partitioned .pvtu. The pieces written back, merged, must be one
mesh that keeps every invariant against the input, with no degenerate tet with
an interior node left at the cut (the seams' second phase), and the field data
must be the whole mesh's figures."""
import json
import os
import shutil
import subprocess
import unittest

import lrtest
import numpy as np
from lrtest import simple
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter

from test_remove_degenerate import degenerate_count

PIECES = 2
SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "parallel_stage.py")


def merged(path):
    """The pieces of a .pvtu as one mesh (the copies of the cut's nodes merged
    by their coordinates), with the global ids as an ordinary point array
    InputNode (the merge drops the global ids attribute)."""
    pieces = lrtest.fetch(simple.XMLPartitionedUnstructuredGridReader(FileName=[path]))
    ids = pieces.GetPointData().GetGlobalIds()
    if ids is not None:
        node = numpy_to_vtk(lrtest.vtk_to_numpy(ids).astype(np.float64), deep=True)
        node.SetName("InputNode")
        pieces.GetPointData().AddArray(node)
    return simple.CleantoGrid(Input=lrtest.producer(pieces))


def run_ranks(folder, stage, rings, name, properties=None):
    """`stage` with SeamRings=`rings` (and `properties`) on two ranks, written to
    <folder>/<name>.pvtu; the field data of each rank."""
    # pvpython is itself a singleton MPI process: its OpenMPI variables would
    # confuse the mpiexec started from it
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    result = subprocess.run(["mpiexec", "--oversubscribe", "-np", str(PIECES), "pvbatch", "--symmetric", SCRIPT,
                             folder, stage, str(rings), name, json.dumps(properties or {})], capture_output=True, text=True, env=env, timeout=900)
    if result.returncode != 0:
        raise AssertionError(result.stdout + result.stderr)
    ranks = []
    for rank in range(PIECES):
        with open(os.path.join(folder, "fields%d.json" % rank)) as f:
            ranks.append(json.load(f))
            ranks[-1]["stderr"] = result.stderr
    return ranks


class DistributedStages(unittest.TestCase):
    """The compressed cube (z' = z/3) at 0.06: degenerate tets everywhere,
    among them some that only a change of a face of the cut repairs."""

    @classmethod
    def setUpClass(cls):
        cls.folder = os.path.join(lrtest.OUTPUT, "parallel")
        shutil.rmtree(cls.folder, ignore_errors=True)
        os.makedirs(cls.folder)
        cls.points, cls.tets = lrtest.meshes.cube_mesh(0.06, "compress", lrtest.OUTPUT)
        # a displacement for Pseudo-Elastic Deform: the top face tilted (only
        # the boundary's values are read)
        cls.shift = np.zeros_like(cls.points)
        cls.shift[:, 2] = 0.04 * cls.points[:, 0] * cls.points[:, 2] / cls.points[:, 2].max()
        lrtest.meshes.write_pieces(cls.folder, cls.points, cls.tets, point_arrays={"Shift": cls.shift})
        cls.input = lrtest.producer(lrtest.meshes.to_unstructured_grid(cls.points, cls.tets))

    def run_stage(self, stage, rings):
        """Runs `stage` (SeamRings=`rings`; -1: the default); checks the merged
        output's invariants and that every rank has the same field data.
        Returns (merged output, field data)."""
        name = "%s-%s" % (stage, rings if rings >= 0 else "default")
        ranks = run_ranks(self.folder, stage, rings, name)
        for r in ranks:
            self.assertEqual(r["ranks"], PIECES)
            self.assertEqual(r["fields"], ranks[0]["fields"], "the ranks' field data differ")
            self.assertNotIn("ERR|", r["stderr"])
        after = merged(os.path.join(self.folder, name + ".pvtu"))
        # output node -> input node: OriginalPointId holds global ids under MPI
        # (reconnection writes none: its nodes keep their own)
        ids = "InputNode" if stage == "ReconnectDPFlips" else "OriginalPointId"
        check = lrtest.fetch(simple.CheckMeshInvariants(Input=self.input, Result=after, OriginalPointIdArray=ids,
                                                        AllowMovedNodes=stage != "ReconnectDPFlips"))
        text = check.GetFieldData().GetAbstractArray("InvariantViolations")
        self.assertEqual(check.GetFieldData().GetArray("InvariantsPassed").GetValue(0), 1,
                         [text.GetValue(i) for i in range(text.GetNumberOfValues())])
        return after, ranks[0]["fields"]

    def test_the_cut_keeps_degenerate_tets_without_the_seam_phase(self):
        # (what makes the other tests able to fail)
        after, fields = self.run_stage("RemoveDegenerateTets", 0)
        self.assertGreater(degenerate_count(after, interior_only=True), 0)
        self.assertNotIn("PieceSeams", fields)
        self.assertEqual(sum(fields["DegenerateLeft"]), degenerate_count(after))

    def test_remove_leaves_nothing_at_the_cut(self):
        before = degenerate_count(self.input)
        after, fields = self.run_stage("RemoveDegenerateTets", -1)
        self.assertEqual(degenerate_count(after, interior_only=True), 0)
        pieces, cut_faces, layer_cells = fields["PieceSeams"]
        self.assertEqual(pieces, PIECES)
        self.assertGreater(cut_faces, 0)
        self.assertGreater(layer_cells, 0)
        # the whole mesh's counts: found = what Compute EE/NE Quality finds in the
        # input, left = what it finds in the output
        self.assertEqual(sum(fields["DegenerateFound"]), before)
        self.assertEqual(sum(fields["DegenerateLeft"]), degenerate_count(after))
        self.assertGreater(sum(fields["SeamDegenerateFound"]), 0)
        nodes = lrtest.point_array(lrtest.fetch(after), "NodeOrigin")
        self.assertEqual(np.count_nonzero(nodes == 1), fields["NodeChanges"][1] + fields["SeamNodeChanges"][1])

    def test_reconnect_changes_the_cut(self):
        after, fields = self.run_stage("ReconnectDPFlips", -1)
        self.assertLess(lrtest.fetch(after).GetNumberOfCells(), len(self.tets))
        self.assertGreater(sum(fields["SeamEdgeRemovalsByRingSize"]) + sum(fields["SeamFaceRemovalsByFaceCount"]), 0)
        # the points are the input's: reconnection moves none
        self.assertEqual(lrtest.fetch(after).GetNumberOfPoints(), lrtest.fetch(self.input).GetNumberOfPoints())

    def test_local_remesh_leaves_nothing_at_the_cut(self):
        after, fields = self.run_stage("LocalRemesh", -1)
        self.assertEqual(degenerate_count(after, interior_only=True), 0)
        counts = lrtest.fetch(simple.ComputeEENEQuality(Input=after)).GetFieldData().GetArray("DegenerateTypeCounts")
        self.assertEqual(fields["DegenerateTypeCountsAfter"], [counts.GetComponent(0, k) for k in range(7)])

    def test_quality_figures_are_the_whole_meshs(self):
        ranks = run_ranks(self.folder, "ComputeEENEQuality", -1, "quality")
        self.assertEqual(ranks[0]["fields"], ranks[1]["fields"])
        serial = lrtest.fetch(simple.ComputeEENEQuality(Input=self.input)).GetFieldData()
        for name in ["DegenerateTypeCounts", "EASStatistics", "EEStatistics", "ClassificationThresholds"]:
            array = serial.GetArray(name)
            expected = [array.GetComponent(0, k) for k in range(array.GetNumberOfComponents())]
            np.testing.assert_allclose(ranks[0]["fields"][name], expected, rtol=1e-12, err_msg=name)

    def test_deform_solves_over_the_whole_mesh(self):
        ranks = run_ranks(self.folder, "PseudoElasticDeform", -1, "deform",
                          {"DisplacementArray": ["POINTS", "Shift"]})
        self.assertEqual(ranks[0]["fields"], ranks[1]["fields"])
        grid = lrtest.meshes.to_unstructured_grid(self.points, self.tets)
        lrtest.meshes.set_point_array(grid, "Shift", self.shift)
        serial = lrtest.fetch(simple.PseudoElasticDeform(Input=lrtest.producer(grid),
                                                         DisplacementArray=["POINTS", "Shift"]))
        pieces = lrtest.fetch(simple.XMLPartitionedUnstructuredGridReader(
            FileName=[os.path.join(self.folder, "deform.pvtu")]))
        ids = lrtest.vtk_to_numpy(pieces.GetPointData().GetGlobalIds())
        moved = lrtest.vtk_to_numpy(pieces.GetPoints().GetData())
        expected = lrtest.vtk_to_numpy(serial.GetPoints().GetData())[ids]
        # the serial motion (up to the solver's tolerance: another node order),
        # the cut's copies of a node moved alike (bit for bit)
        np.testing.assert_allclose(moved, expected, atol=1e-7)
        self.assertGreater(np.abs(moved - self.points[ids]).max(), 0.01)
        order = np.argsort(ids, kind="stable")
        same = ids[order][1:] == ids[order][:-1]
        self.assertGreater(np.count_nonzero(same), 0)
        np.testing.assert_array_equal(moved[order][1:][same], moved[order][:-1][same])
        self.assertEqual(ranks[0]["fields"]["DeformIterations"], [serial.GetFieldData().GetArray("DeformIterations").GetValue(0)])

    def test_bad_input_on_one_rank_fails_every_rank_without_hanging(self):
        folder = os.path.join(self.folder, "bad")
        os.makedirs(folder, exist_ok=True)
        lrtest.meshes.write_pieces(folder, self.points, self.tets)
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(os.path.join(folder, "cube_1.vtu"))
        reader.Update()
        piece = reader.GetOutput()
        piece.GetPoints().SetPoint(5, float("nan"), 0.5, 0.1)
        writer = vtkXMLUnstructuredGridWriter()
        writer.SetFileName(os.path.join(folder, "cube_1.vtu"))
        writer.SetInputData(piece)
        writer.SetDataModeToBinary()
        writer.Write()
        ranks = run_ranks(folder, "RemoveDegenerateTets", -1, "bad")  # (a hang would time out)
        self.assertEqual([r["cells"] for r in ranks], [0, 0])
        self.assertIn("NaN or infinite coordinates", ranks[0]["stderr"])
        self.assertIn("failed on another rank", ranks[0]["stderr"])


if __name__ == "__main__":
    unittest.main()
