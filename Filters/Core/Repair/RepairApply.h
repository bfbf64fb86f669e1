// Making a checked repair: the cavity replaced, the centre created or moved,
// and what the new tets inherit from the slots they replace.
#pragma once

#include "Mesh/TrackedMesh.h"
#include "Repair/RepairPlan.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
/// Makes a checked plan: removes `cavity` (the plan's, or a larger one when
/// more was changed with it), adds `tets` (kNewNode for the plan's new node) and
/// moves or creates the centre. Returns the new tets' slots, or nothing (the mesh
/// as it was, but for an unused new node) when the mesh refuses the edit.
/// `centre` gets the centre's id (the new node's, when it makes one).
std::vector<Index> ApplyRepair(TetMesh& mesh, const RepairPlan& plan, const std::vector<Index>& cavity,
  const std::vector<Tet>& tets, Index& centre);

/// ApplyRepair on a tracked mesh: the new slots' origin from `parents` (a
/// cavity slot per new tet), their region the cavity's and their kind the
/// plan's; the centre's event logged when it is new or moves, and the plan's
/// deleted nodes. Returns the new slots, or nothing as ApplyRepair does.
std::vector<Index> ApplyTrackedRepair(TrackedMesh& mesh, const RepairPlan& plan, const std::vector<Index>& cavity,
  const std::vector<Tet>& tets, const std::vector<Index>& parents);

/// What new tets inherit from the slots they replace (read before the edit
/// frees those slots): each its parent's origin, and the cavity's region (one
/// region: the edits never join two). Pass() writes them, and the edit's
/// kind, for the new slots (slot i from parents[i]).
class SlotInheritance
{
public:
  SlotInheritance(const std::vector<Index>& parents, const TrackedMesh& mesh);
  void Pass(TrackedMesh& mesh, const std::vector<Index>& slots, EditKind kind) const;

private:
  std::int64_t Region;
  std::vector<Index> Origin;
};

} // namespace localremesh
