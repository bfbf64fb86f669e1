"""Run by test_parallel.py under `mpiexec -np N pvbatch --symmetric` (every rank
runs this script): each rank reads its piece of <folder>/cube.pvtu, applies
<stage> with SeamRings=<rings> and the properties of the JSON object
[properties], and the pieces are written to <folder>/<out>.pvtu;
rank 0 writes the output's field data (the whole mesh's figures) to
<folder>/fields<rank>.json."""
import json
import os
import sys

from paraview import simple
from vtkmodules.vtkParallelCore import vtkMultiProcessController

folder, stage, rings, out = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
properties = json.loads(sys.argv[5]) if len(sys.argv) > 5 else {}
simple.LoadPlugin(os.environ["LOCALREMESH_PLUGIN"], remote=False, ns=vars(simple))
controller = vtkMultiProcessController.GetGlobalController()
reader = simple.XMLPartitionedUnstructuredGridReader(FileName=[os.path.join(folder, "cube.pvtu")])
# (rings < 0: the default, or a stage without the property)
if rings >= 0:
    properties["SeamRings"] = rings
result = getattr(simple, stage)(Input=reader, **properties)
result.UpdatePipeline()
piece = result.GetClientSideObject().GetOutputDataObject(0)
fields = {}
fd = piece.GetFieldData()
for a in range(fd.GetNumberOfArrays()):
    array = fd.GetArray(a)
    if array is not None:
        fields[array.GetName()] = [array.GetComponent(t, k) for t in range(array.GetNumberOfTuples())
                                   for k in range(array.GetNumberOfComponents())]
with open(os.path.join(folder, "fields%d.json" % controller.GetLocalProcessId()), "w") as f:
    json.dump({"ranks": controller.GetNumberOfProcesses(), "cells": piece.GetNumberOfCells(), "fields": fields}, f)
simple.SaveData(os.path.join(folder, out + ".pvtu"), proxy=result, DataMode="Binary")
