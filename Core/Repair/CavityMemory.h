// Beyond the paper: what a removal found out about a plan, remembered while
// nothing it read changed. A plan's searches read only its cavity and the tets
// at the cavity's nodes (the best point of its centre: the cavity's boundary;
// a reconnected try, LocalCopy.h: those tets); every edit stamps the nodes of
// the tets it makes, so a plan whose cavity nodes carry no stamp after a
// search would repeat it to the bit. Neighbouring flat tets propose the same
// splits, collapses and moves: on the 8x squashed cube the 5,170 reconnected
// tries were 806 distinct plans.
#pragma once

#include "Mesh/TetMesh.h"
#include "Repair/RepairPlan.h"

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace localremesh
{
/// Stamps of a removal's edits: Stamp counts them, Node[v] is the Stamp of the
/// last edit that made a tet at node v.
struct EditStamps
{
  std::uint32_t Stamp = 1;
  std::vector<std::uint32_t> Node;

  /// Whether no edit made a tet at a node of `slots` after `stamp`.
  bool UnchangedSince(const TetMesh& mesh, const std::vector<Index>& slots, std::uint32_t stamp) const;
};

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
} // namespace localremesh
