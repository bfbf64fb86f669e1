#include "Quality/DistanceMeasures.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace localremesh
{
namespace
{
struct SegmentPair
{
  double Distance2; ///< squared
  bool Crossing;
  double S, T;      ///< the closest points
};

// Closest points of segments p + s d1 and q + t d2, s, t in [0, 1].
SegmentPair SegmentDistance(const Vec3& p, const Vec3& d1, const Vec3& q, const Vec3& d2)
{
  const Vec3 r = p - q;
  const double a = Dot(d1, d1), e = Dot(d2, d2), b = Dot(d1, d2);
  const double c = Dot(d1, r), f = Dot(d2, r);
  const double denominator = a * e - b * b; // |d1 x d2|^2 >= 0 up to rounding
  bool crossing = false;
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0)
  {
    // both degenerate
  }
  else if (a <= 0.0)
  {
    t = std::clamp(f / e, 0.0, 1.0);
  }
  else if (e <= 0.0)
  {
    s = std::clamp(-c / a, 0.0, 1.0);
  }
  else
  {
    if (denominator > 0.0)
    {
      const double sLine = (b * f - c * e) / denominator;
      const double tLine = (a * f - b * c) / denominator;
      crossing = sLine > 0.0 && sLine < 1.0 && tLine > 0.0 && tLine < 1.0;
      s = std::clamp(sLine, 0.0, 1.0);
    }
    t = (b * s + f) / e;
    if (t < 0.0)
    {
      t = 0.0;
      s = std::clamp(-c / a, 0.0, 1.0);
    }
    else if (t > 1.0)
    {
      t = 1.0;
      s = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  const Vec3 gap = (p + s * d1) - (q + t * d2);
  return { Norm2(gap), crossing, s, t };
}
} // namespace

EdgeEdgeDistance MinEdgeEdgeDistance(const TetGeometry& g)
{
  EdgeEdgeDistance best;
  double best2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
  {
    const int j = 5 - i;
    const SegmentPair pair =
      SegmentDistance(g.P[kTetEdges[i][0]], g.Edge[i], g.P[kTetEdges[j][0]], g.Edge[j]);
    double distance2 = pair.Distance2;
    if (pair.Crossing)
    {
      // Eq. 5 literally: the line distance Det / |e1 x e2|, more accurate than
      // the difference of two nearly equal points.
      distance2 = g.Det * g.Det / Norm2(Cross(g.Edge[i], g.Edge[j]));
    }
    if (distance2 < best2)
    {
      best2 = distance2;
      best.Edge = i;
      best.Crossing = pair.Crossing;
      best.S = pair.S;
      best.T = pair.T;
    }
  }
  best.Distance = std::sqrt(best2);
  return best;
}

NodeEdgeDistance MinNodeEdgeDistance(const TetGeometry& g)
{
  NodeEdgeDistance best;
  best.Distance = std::numeric_limits<double>::infinity();
  for (int f = 0; f < 4; ++f)
  {
    const int* v = kTetFaces[f];
    // the face's edges, each with the node opposite it in the face
    int longestEdge = -1, node = -1;
    double longest = -1.0;
    for (int k = 0; k < 3; ++k)
    {
      const int e = kTetEdgeIndex[v[(k + 1) % 3]][v[(k + 2) % 3]];
      if (g.Length[e] > longest)
      {
        longest = g.Length[e];
        longestEdge = e;
        node = v[k];
      }
    }
    const double altitude = longest > 0.0 ? g.FaceNormalLength[f] / longest : 0.0;
    if (altitude < best.Distance)
    {
      best = { altitude, node, longestEdge };
    }
  }
  return best;
}

double ShortestEdge(const TetGeometry& g, int* edge)
{
  const double* shortest = std::min_element(g.Length, g.Length + 6);
  if (edge)
  {
    *edge = static_cast<int>(shortest - g.Length);
  }
  return *shortest;
}

NodeFaceDistance MinNodeFaceDistance(const TetGeometry& g)
{
  // The distance of node k to its opposite face is |Det| / |FaceNormal[k]|,
  // smallest for the face of largest area.
  const int node = static_cast<int>(
    std::max_element(g.FaceNormalLength, g.FaceNormalLength + 4) - g.FaceNormalLength);
  NodeFaceDistance result;
  result.Node = node;
  const Vec3& n = g.FaceNormal[node];
  if (g.FaceNormalLength[node] <= 0.0)
  {
    return result; // every face degenerate: all points on a line
  }
  result.Distance = std::abs(g.Det) / g.FaceNormalLength[node];
  // Barycentric coordinates of the projection: the components along n of the
  // sub-triangle area vectors, which the out-of-plane offset does not change.
  const Vec3& x = g.P[node];
  const int* v = kTetFaces[node];
  bool inside = true;
  for (int k = 0; k < 3 && inside; ++k)
  {
    const Vec3& b = g.P[v[(k + 1) % 3]];
    const Vec3& c = g.P[v[(k + 2) % 3]];
    inside = Dot(n, Cross(b - x, c - x)) > 0.0;
  }
  result.ProjectsInside = inside;
  return result;
}
} // namespace localremesh
