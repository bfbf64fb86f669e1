// The Type I-IV classification of flat tetrahedra (§2.3, Table 1, thresholds of §3.2).
#pragma once

#include "Quality/TetQuality.h"

#include <array>
#include <cstdint>
#include <string>

namespace localremesh
{
enum DegenerateType : int
{
  NotATet = -1,
  Fine = 0,
  TypeI = 1,   ///< crossing diagonals, quadrilateral footprint: small EE
  TypeII = 2,  ///< a node near an edge: small NE
  TypeIII = 3, ///< a node over the opposite face, triangular footprint: NF real
  TypeIV = 4,  ///< a short edge: small SE
  Inverted = 5 ///< V <= 0, decided by the exact orientation predicate
};

/// Defaults are the optimised thresholds of §3.2, as fractions of the mean edge.
struct ClassificationThresholds
{
  double SE = 0.2;
  double NE = 0.21;
  double EAS = 0.2;
  double EE = 0.18;
};

/// A positive tet is degenerate when its EAS is below thresholds.EAS (§3.2), and its type then
/// goes by priority IV, II, III, I (§2.3). `orientation` is Orient3D of the tet's nodes.
DegenerateType Classify(
  const TetQuality& q, int orientation, const ClassificationThresholds& thresholds);

/// The same from the tet's points: Classify(ComputeTetQuality(p), Orient3D(p), thresholds),
/// with the distance measures computed only for a positive tet below the EAS threshold (the
/// others are Inverted or Fine whatever they are): most tets of a mesh cost one angle pass.
/// `eas` and `minDihedral` (optional) get the tet's EAS and smallest dihedral angle (degrees),
/// as ComputeTetQuality gives them.
DegenerateType ClassifyTet(const Vec3 (&p)[4], const ClassificationThresholds& thresholds, double* eas = nullptr,
  double* minDihedral = nullptr);

/// How many types there are, NotATet to Inverted: arrays of counts per type
/// are indexed by type + 1.
constexpr int kNumberOfDegenerateTypes = Inverted - NotATet + 1;
using CountsByType = std::array<std::int64_t, kNumberOfDegenerateTypes>;

/// Display name of a type ("Fine", "Type I", ..., "Inverted", "Not a tet"):
/// the one place the names are written.
const char* DegenerateTypeName(int type);
/// The name without spaces, each word capitalised ("NotATet", "TypeIII"): the
/// component and array names of the field data.
std::string DegenerateTypeKey(int type);
} // namespace localremesh
