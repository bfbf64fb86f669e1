// Making a checked repair: the cavity replaced, the centre created or moved,
// and what the new tets inherit from the slots they replace.
#pragma once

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

/// ApplyRepair, and the per-slot arrays of the new tets: `origin` (the input
/// tet a slot inherits cell data from) from `parents` (a cavity slot per new
/// tet), `region` (when not empty) the cavity's, `repair` the plan's Kind.
std::vector<Index> ApplyTrackedRepair(TetMesh& mesh, const RepairPlan& plan, const std::vector<Index>& cavity,
  const std::vector<Tet>& tets, const std::vector<Index>& parents, std::vector<std::int64_t>& region,
  std::vector<Index>& origin, std::vector<std::uint8_t>& repair, Index& centre);

/// What new tets inherit from the slots they replace (read before the edit
/// frees those slots): each its parent's `origin`, and the cavity's `region`
/// (one region: the edits never join two). Pass() writes them, and the
/// repair's kind, for the new slots (slot i from parents[i]).
class SlotInheritance
{
public:
  SlotInheritance(const std::vector<Index>& parents, const std::vector<std::int64_t>& region,
    const std::vector<Index>& origin);
  void Pass(const TetMesh& mesh, const std::vector<Index>& slots, EditKind kind,
    std::vector<std::int64_t>& region, std::vector<Index>& origin, std::vector<std::uint8_t>& repair) const;

private:
  std::int64_t Region;
  std::vector<Index> Origin;
};

} // namespace localremesh
