// Every measure of the quality stage for one tetrahedron, in one pass.
#pragma once

#include "Quality/DistanceMeasures.h"
#include "Quality/ShapeMeasures.h"

namespace localremesh
{
struct TetQuality
{
  double SF = 0, NSR = 0, QS = 0, QSNormalized = 0, EAS = 0;
  double MinDihedral = 0, MaxDihedral = 0; ///< degrees
  /// EE, NE, SE, NF divided by the mean edge length (0 when all nodes coincide).
  double EE = 0, NE = 0, SE = 0, NF = 0;
  EdgeEdgeDistance EEDetail;   ///< absolute distance, which pair, crossing
  NodeEdgeDistance NEDetail;   ///< absolute distance, which node and edge
  NodeFaceDistance NFDetail;   ///< absolute distance, which node, "NF real"
  int ShortestEdgeIndex = 0;
};

TetQuality ComputeTetQuality(const Vec3 (&p)[4]);

/// The measures and objectives hold (to rounding) for coordinates and edge
/// lengths within these bounds: they take up to the eighth power of a length,
/// which leaves the doubles' normal range beyond about 1e38 and 1e-38. The
/// stages refuse a mesh outside them (scaled by a power of ten, it fits).
constexpr double kLargestCoordinate = 1e30;
constexpr double kSmallestMeshExtent = 1e-30;
} // namespace localremesh
