// The rule every size change lives under (Local Remesh, §2.2 with the repairs'
// rules of §2.3): checked as a repair is, but the local minimum quality may
// stay (not rise), kept by the tets around a change; no more degenerate tets
// than were removed; and a change that fails alone tried with its
// neighbourhood reconnected. Shared by the split and the collapse.
#pragma once

#include "Mesh/MeshLocks.h"
#include "Repair/RepairCheck.h"
#include "Size/EdgeSizing.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
/// An edge out of the band, by its length over its target.
struct SizedEdge
{
  double Ratio; ///< length / target
  Index A, B, Seed;
  bool operator<(const SizedEdge& o) const
  {
    return this->Ratio != o.Ratio ? this->Ratio < o.Ratio
                                  : (this->A != o.A ? this->A < o.A : this->B < o.B);
  }
};

/// What a candidate's try found: a change to make (Plan and its edit), or
/// none (an empty edit).
struct SizeChange
{
  bool Reconnected = false; ///< a try with reconnection was made
  RepairPlan Plan;
  CavityEdit Edit;
  bool Found() const { return !this->Edit.Empty(); }
};

class SizeRule
{
public:
  SizeRule(const TrackedMesh& tracked, const LockedFaceSet& locked, const std::vector<double>& size,
    const SizeOptions& options, const SizeMemory* memory)
    : Tracked(tracked), Mesh(tracked.Mesh), Locked(locked), Size(size), Options(options), Memory(memory)
  {
  }
  /// EvaluateRepair under the size rule: the local minimum must not drop. A
  /// change that lowers the minimum of the tets it replaces keeps it when its
  /// new tets stay above the lowest of the tets around them (sharing a face
  /// with the cavity): it makes no new local worst, and needs no reconnection.
  /// Such a change must also leave no edge out of the band (else the splits of
  /// a pinched mesh make short edges no collapse can take: tested).
  RepairOutcome Evaluate(const RepairPlan& plan) const;
  /// A collapse must not make an edge the next split would cut again: the tets
  /// of its cavity without `keep` get it instead of the node that goes.
  bool NoLongEdges(Index keep, const RepairPlan& plan) const;
  bool NoLongEdges(Index keep, const std::vector<Tet>& tets) const;
  /// `lowest`: the objective's minimum over the added tets; with EAS at or above
  /// the EAS threshold none of them is degenerate (ClassifyTet's gate).
  bool NoMoreDegenerate(const RepairPlan& plan, const CavityEdit& edit) const;
  /// A split or collapse that lowers the quality alone, made when it and the
  /// reconnection of its neighbourhood together raise it (LocalCopy.h); `keep`:
  /// a collapse's kept node (kNewNode for a split).
  void WithReconnection(const SizedEdge& e, SizeChange& change, const RepairOutcome& outcome, Index keep) const;

  const TrackedMesh& Tracked;
  const TetMesh& Mesh; ///< Tracked's
  const LockedFaceSet& Locked;
  const std::vector<double>& Size;
  const SizeOptions& Options;
  const SizeMemory* Memory; ///< optional: the tries with reconnection that failed

private:
  bool AboveAround(const RepairPlan& plan, double quality) const;
  /// Every edge of these tets is in the band (kNewNode: the plan's new node,
  /// its target interpolated from its source's).
  bool AllEdgesInBand(const RepairPlan& plan, const std::vector<Tet>& tets) const;
};
} // namespace localremesh
