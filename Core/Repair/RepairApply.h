// Making a checked repair: its centre created or moved, and its edit made on
// the tracked mesh (TrackedMesh::Apply).
#pragma once

#include "Mesh/TrackedMesh.h"
#include "Repair/RepairPlan.h"

#include <vector>

namespace localremesh
{
/// Makes a checked plan's edit (its Removed: the plan's cavity, or a larger one
/// when more was changed with it; kNewNode in Added: the plan's new node), of
/// the plan's kind, and creates or moves the centre, logging its event and the
/// plan's deleted nodes. Returns the new slots, or nothing (the mesh as it was,
/// but for an unused new node) when the mesh refuses the edit.
std::vector<Index> ApplyRepair(TrackedMesh& mesh, const RepairPlan& plan, const CavityEdit& edit);
} // namespace localremesh
