// Beyond the paper: what a removal found out about a plan, remembered while
// nothing it read changed. A plan's searches read only its cavity and the tets
// at the cavity's nodes (the best point of its centre: the cavity's boundary;
// a reconnected try, LocalCopy.h: those tets); every edit stamps the nodes of
// the tets it makes (TrackedMesh::Stamps), so a plan whose cavity nodes carry
// no stamp after a search would repeat it to the bit. Neighbouring flat tets
// propose the same splits, collapses and moves: on the 8x squashed cube the
// 5,170 reconnected tries were 806 distinct plans.
#pragma once

#include "Mesh/EditStamps.h"
#include "Mesh/PointSource.h"
#include "Mesh/TetMesh.h"
#include "Repair/RepairPlan.h"

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace localremesh
{
/// What a plan is, for a search on it: kind, centre, position (bits),
/// deleted nodes and cavity slots.
std::vector<std::int64_t> PlanKey(const RepairPlan& plan);

/// Values by plan, each valid while the plan's cavity is unchanged.
template <class Value>
class CavityMemory
{
public:
  /// The value remembered for `plan`, if its cavity is unchanged since.
  const Value* Find(const TetMesh& mesh, const RepairPlan& plan, const EditStamps& stamps) const
  {
    const auto it = this->Values.find(PlanKey(plan));
    return it != this->Values.end() && stamps.UnchangedSince(mesh, plan.Cavity, it->second.first)
      ? &it->second.second
      : nullptr;
  }
  void Remember(const RepairPlan& plan, const EditStamps& stamps, Value value)
  {
    this->Values[PlanKey(plan)] = { stamps.Stamp, std::move(value) };
  }

private:
  std::map<std::vector<std::int64_t>, std::pair<std::uint32_t, Value>> Values;
};

/// Where a plan's centre goes (CentrePlacer, LastResorts.h), as asked from its
/// start.
struct Placement
{
  bool Placed = false;
  Vec3 Position{};
  PointSource Source;
};

/// What the removals of one run know of their plans (StageContext::Repairs:
/// Local Remesh's rounds share it), by the stamps of the mesh they edit.
struct RepairMemory
{
  CavityMemory<bool> FailedTries; ///< reconnected tries that raised nothing (their plans as planned)
  CavityMemory<Placement> Placements;
};
} // namespace localremesh
