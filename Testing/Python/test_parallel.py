"""Reconnect (DP Flips) in ParaView's distributed engine: two ranks of pvbatch, each
repairing its piece; the merged result must keep every invariant, including
conformity across the partition."""
import os
import shutil
import subprocess
import unittest

import lrtest
import numpy as np
from lrtest import simple
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

PIECES = 2


def write_pieces(folder):
    """The compressed cube cut in two by x = 1/2 (cell centroids), as a .pvtu."""
    points, tets = lrtest.meshes.cube_mesh(0.1, "compress", lrtest.OUTPUT)
    x = points[tets].mean(axis=1)[:, 0]
    names = []
    for piece, mask in enumerate([x < 0.5, x >= 0.5]):
        used, inverse = np.unique(tets[mask], return_inverse=True)
        writer = vtkXMLUnstructuredGridWriter()
        writer.SetFileName(os.path.join(folder, "cube_%d.vtu" % piece))
        writer.SetInputData(lrtest.meshes.to_unstructured_grid(points[used], inverse.reshape(-1, 4)))
        writer.SetDataModeToBinary()
        writer.Write()
        names.append("cube_%d.vtu" % piece)
    with open(os.path.join(folder, "cube.pvtu"), "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="PUnstructuredGrid" version="0.1" '
                'byte_order="LittleEndian" header_type="UInt64">\n<PUnstructuredGrid GhostLevel="0">\n'
                '<PPoints><PDataArray type="Float64" NumberOfComponents="3"/></PPoints>\n%s\n'
                '</PUnstructuredGrid>\n</VTKFile>\n' % "\n".join('<Piece Source="%s"/>' % n for n in names))
    return len(tets)


class DistributedReconnection(unittest.TestCase):
    def test_two_ranks(self):
        folder = os.path.join(lrtest.OUTPUT, "parallel")
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        tets = write_pieces(folder)
        # pvpython is itself a singleton MPI process: its OpenMPI variables would
        # confuse the mpiexec started from it
        env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "parallel_reconnect.py")
        result = subprocess.run(["mpiexec", "--oversubscribe", "-np", str(PIECES), "pvbatch", "--symmetric", script, folder],
                                capture_output=True, text=True, env=env, timeout=600)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        for rank in range(PIECES):
            with open(os.path.join(folder, "rank%d.txt" % rank)) as f:
                ranks, cells, passed = map(int, f.read().split())
            self.assertEqual(ranks, PIECES)
            self.assertGreater(cells, 0)
            self.assertEqual(passed, 1, "rank %d broke an invariant of its piece" % rank)
        # the pieces together: duplicate nodes on the cut merged, then checked as one mesh
        before = simple.CleantoGrid(Input=simple.XMLPartitionedUnstructuredGridReader(
            FileName=[os.path.join(folder, "cube.pvtu")]))
        after = simple.CleantoGrid(Input=simple.XMLPartitionedUnstructuredGridReader(
            FileName=[os.path.join(folder, "out.pvtu")]))
        check = lrtest.fetch(simple.CheckMeshInvariants(Input=before, Result=after))
        text = check.GetFieldData().GetAbstractArray("InvariantViolations")
        self.assertEqual(check.GetFieldData().GetArray("InvariantsPassed").GetValue(0), 1,
                         [text.GetValue(i) for i in range(text.GetNumberOfValues())])
        self.assertEqual(lrtest.fetch(before).GetNumberOfCells(), tets)
        self.assertLess(check.GetNumberOfCells(), tets)  # reconnection changed something


if __name__ == "__main__":
    unittest.main()
