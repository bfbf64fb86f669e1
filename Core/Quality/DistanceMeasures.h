// The paper's new length measures (§2.1, Eqs. 5-6) and the two it uses beside
// them for classification (§2.3, §3.2). Lengths here are absolute; the quality
// stage divides them by the tet's mean edge length.
#pragma once

#include "Quality/TetGeometry.h"

namespace localremesh
{
struct EdgeEdgeDistance
{
  double Distance = 0.0; ///< closest distance between the two segments
  int Edge = 0;          ///< one edge of the closest opposite pair (the other is 5 - Edge)
  /// The closest points of the two lines lie strictly inside both edges: the
  /// "crossing diagonals" of a quadrilateral footprint (Type I). Then Distance
  /// equals Eq. 5's line distance |s.(e1 x e2)| / |e1 x e2|.
  bool Crossing = false;
  /// The closest points: at fraction S along Edge (from its first node) and T
  /// along the opposite edge.
  double S = 0.0, T = 0.0;
};

struct NodeEdgeDistance
{
  double Distance = 0.0; ///< Eq. 6 minimised over the 12 (node, edge-in-its-face) pairs
  int Node = 0;
  int Edge = 0;          ///< kTetEdges index of the edge nearest to Node
};

struct NodeFaceDistance
{
  double Distance = 0.0; ///< smallest distance of a node to the plane of its opposite face
  int Node = 0;          ///< the node attaining it
  /// "NF real" (§3.2): that node's projection falls strictly inside its opposite
  /// face, i.e. the footprint is a triangle (Type III) rather than a quadrilateral.
  bool ProjectsInside = false;
};

/// Eq. 5 over the three opposite edge pairs, as a segment-to-segment distance.
EdgeEdgeDistance MinEdgeEdgeDistance(const TetGeometry& g);
/// Eq. 6. Within a face the smallest of the three node-to-line distances is the
/// altitude onto the longest edge, whose foot is always inside that edge, so
/// line and segment distances agree and this is both.
NodeEdgeDistance MinNodeEdgeDistance(const TetGeometry& g);
/// Shortest edge length; its index in kTetEdges goes to *edge when given.
double ShortestEdge(const TetGeometry& g, int* edge = nullptr);
NodeFaceDistance MinNodeFaceDistance(const TetGeometry& g);
} // namespace localremesh
