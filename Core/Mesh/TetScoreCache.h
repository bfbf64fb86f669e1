// What the sweeps of Local Remesh compute for every tet from its nodes and
// their positions (its objective and its type), kept from one stage to the next: an entry holds while its slot has the
// same nodes at the same places, so that a sweep after a local edit pays for
// what the edit changed, not for the mesh size.
#pragma once

#include "Mesh/TetMesh.h"
#include "Quality/DegenerateClassification.h"
#include "Quality/QualityObjective.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
class TetScoreCache
{
public:
  /// The values hold for this mesh, objective and thresholds only.
  /// `tracks` false: for one sweep that edits the mesh itself only (no record
  /// of the nodes and positions the entries are for: Sync forgets nothing),
  /// and no types.
  TetScoreCache(const TetMesh& mesh, Objective objective, const ClassificationThresholds& thresholds,
    bool tracks = true)
    : Mesh(&mesh), Kind(objective), Thresholds(thresholds), Tracks(tracks)
  {
  }

  /// Whether a stage working with these may use the entries.
  bool Serves(const TetMesh& mesh, Objective objective) const
  {
    return &mesh == this->Mesh && objective == this->Kind;
  }
  /// Whether a stage may read and set types (a tracking cache for this mesh and thresholds).
  bool Serves(const TetMesh& mesh, const ClassificationThresholds& thresholds) const;

  /// Forgets the entries of slots that no longer hold the same nodes at the
  /// same positions. Call before reading entries after the mesh was edited.
  void Sync();
  /// Slot t holds a new tet (made after the last Sync): forgets its entries.
  void Renew(Index t);

  bool HasObjective(Index t) const { return this->Known[t] & kObjective; }
  bool HasType(Index t) const { return this->Known[t] & kType; }
  bool HasDihedral(Index t) const { return this->Known[t] & kDihedral; }
  /// Entries of distinct slots may be set in parallel.
  void SetObjective(Index t, double objective)
  {
    this->Quality[t] = objective;
    this->Known[t] |= kObjective;
  }
  /// (Only a tracking cache keeps types.)
  void SetType(Index t, DegenerateType type, double eas)
  {
    this->Type[t] = static_cast<std::int8_t>(type);
    this->EAS[t] = eas;
    this->Known[t] |= kType;
  }
  /// (Only a tracking cache keeps the smallest dihedral angles.)
  void SetDihedral(Index t, double degrees)
  {
    this->Dihedral[t] = degrees;
    this->Known[t] |= kDihedral;
  }

  std::vector<double> Quality;         ///< TetObjective of the slot's tet
  std::vector<std::int8_t> Type;       ///< its DegenerateType
  std::vector<double> EAS;             ///< its equiangle skew (as ClassifyTet gives it)
  std::vector<double> Dihedral;        ///< its smallest dihedral angle, degrees (as ClassifyTet gives it)

private:
  enum : std::uint8_t
  {
    kObjective = 1,
    kType = 2,      ///< Type and EAS
    kDihedral = 4
  };
  void Resize(Index slots);

  const TetMesh* Mesh;
  Objective Kind;
  ClassificationThresholds Thresholds;
  bool Tracks;
  std::vector<Tet> Nodes;   ///< the tet of each slot the entries are for
  std::vector<Vec3> Points; ///< the node positions they are for
  std::vector<std::uint8_t> Known;
};
} // namespace localremesh
