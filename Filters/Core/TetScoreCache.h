// What the sweeps of Local Remesh compute for every tet from its nodes and
// their positions (its objective, which of its faces and edges are locked, its
// type), kept from one stage to the next: an entry holds while its slot has the
// same nodes at the same places, so that a sweep after a local edit pays for
// what the edit changed, not for the mesh size.
#pragma once

#include "DegenerateClassification.h"
#include "MeshLocks.h"
#include "QualityObjective.h"
#include "TetMesh.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
class TetScoreCache
{
public:
  /// The values hold for this mesh, its locks, objective and thresholds only.
  TetScoreCache(const TetMesh& mesh, const LockedFaceSet& locked, Objective objective,
    const ClassificationThresholds& thresholds)
    : Mesh(&mesh), Locked(&locked), Kind(objective), Thresholds(thresholds)
  {
  }

  /// Whether a stage working with these may use the entries.
  bool Serves(const TetMesh& mesh, const LockedFaceSet& locked, Objective objective) const
  {
    return &mesh == this->Mesh && &locked == this->Locked && objective == this->Kind;
  }
  bool Serves(const TetMesh& mesh, const ClassificationThresholds& thresholds) const;

  /// Forgets the entries of slots that no longer hold the same nodes at the
  /// same positions. Call before reading entries after the mesh was edited.
  void Sync();
  /// Slot t holds a new tet (made after the last Sync): forgets its entries.
  void Renew(Index t);

  bool HasObjective(Index t) const { return this->Known[t] & kObjective; }
  bool HasType(Index t) const { return this->Known[t] & kType; }
  /// Entries of distinct slots may be set in parallel.
  void SetObjective(Index t, double objective, std::uint16_t lockBits)
  {
    this->Quality[t] = objective;
    this->LockBits[t] = lockBits;
    this->Known[t] |= kObjective;
  }
  void SetType(Index t, DegenerateType type, double eas)
  {
    this->Type[t] = static_cast<std::int8_t>(type);
    this->EAS[t] = eas;
    this->Known[t] |= kType;
  }

  std::vector<double> Quality;         ///< TetObjective of the slot's tet
  std::vector<std::uint16_t> LockBits; ///< its locked faces and edges (Reconnection.cpp)
  std::vector<std::int8_t> Type;       ///< its DegenerateType
  std::vector<double> EAS;             ///< its equiangle skew (as ClassifyTet gives it)

private:
  enum : std::uint8_t
  {
    kObjective = 1, ///< Objective and LockBits
    kType = 2       ///< Type and EAS
  };
  void Resize(Index slots);

  const TetMesh* Mesh;
  const LockedFaceSet* Locked;
  Objective Kind;
  ClassificationThresholds Thresholds;
  std::vector<Tet> Nodes;   ///< the tet of each slot the entries are for
  std::vector<Vec3> Points; ///< the node positions they are for
  std::vector<std::uint8_t> Known;
};
} // namespace localremesh
