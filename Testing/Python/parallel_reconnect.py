"""Run by test_parallel.py under `mpiexec -np 2 pvbatch --symmetric` (every rank runs
this script): each rank reads its piece of
<folder>/cube.pvtu, reconnects it (the faces on the piece boundary are boundary
faces of the piece, hence locked), checks its own invariants, and the pieces are
written to <folder>/out.pvtu."""
import os
import sys

from paraview import simple
from vtkmodules.vtkParallelCore import vtkMultiProcessController

folder = sys.argv[1]
simple.LoadPlugin(os.environ["LOCALREMESH_PLUGIN"], remote=False, ns=vars(simple))
controller = vtkMultiProcessController.GetGlobalController()
reader = simple.XMLPartitionedUnstructuredGridReader(FileName=[os.path.join(folder, "cube.pvtu")])
reconnect = simple.ReconnectDPFlips(Input=reader)
check = simple.CheckMeshInvariants(Input=reader, Result=reconnect)
check.UpdatePipeline()
piece = check.GetClientSideObject().GetOutputDataObject(0)
passed = piece.GetFieldData().GetArray("InvariantsPassed").GetValue(0)
with open(os.path.join(folder, "rank%d.txt" % controller.GetLocalProcessId()), "w") as f:
    f.write("%d %d %d\n" % (controller.GetNumberOfProcesses(), piece.GetNumberOfCells(), passed))
simple.SaveData(os.path.join(folder, "out.pvtu"), proxy=reconnect, DataMode="Binary")
