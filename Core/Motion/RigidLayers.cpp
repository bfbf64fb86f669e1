#include "Motion/RigidLayers.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace localremesh
{
Vec3 RigidMotion::Displacement(const Vec3& x) const
{
  if (this->IsTranslation)
  {
    return this->Shift;
  }
  const Vec3 r = x - this->Centre;
  const auto& R = this->Rotation;
  Vec3 y;
  for (int a = 0; a < 3; ++a)
  {
    y[a] = R[3 * a] * r[0] + R[3 * a + 1] * r[1] + R[3 * a + 2] * r[2] + this->Target[a];
  }
  return y - x;
}

RigidMotion FitRigidMotion(const std::vector<Vec3>& points, const std::vector<Vec3>& d, double& misfit)
{
  RigidMotion motion;
  misfit = 0.0;
  if (points.empty())
  {
    return motion;
  }
  motion.Shift = d[0];
  if (std::all_of(d.begin(), d.end(), [&d](const Vec3& v) { return v == d[0]; }))
  {
    return motion; // exactly a translation: no rounding from a rotation
  }
  motion.IsTranslation = false;
  // Centred coordinates keep the fit accurate far from the origin.
  const double n = static_cast<double>(points.size());
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), target = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      centre[a] += points[i][a] / n;
      target[a] += (points[i][a] + d[i][a]) / n;
    }
  }
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    Eigen::Vector3d p, q;
    for (int a = 0; a < 3; ++a)
    {
      p[a] = points[i][a] - centre[a];
      q[a] = points[i][a] + d[i][a] - target[a];
    }
    H += p * q.transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
  flip(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d R = svd.matrixV() * flip * svd.matrixU().transpose();
  for (int a = 0; a < 3; ++a)
  {
    motion.Centre[a] = centre[a];
    motion.Target[a] = target[a];
    for (int b = 0; b < 3; ++b)
    {
      motion.Rotation[3 * a + b] = R(a, b);
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    misfit = std::max(misfit, Norm(motion.Displacement(points[i]) - d[i]));
  }
  return motion;
}

namespace
{
bool Moving(const Vec3& d)
{
  return d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0;
}
}

namespace
{
// The displacement of a layer node of a patch that does not move rigidly: the
// mean of its neighbours' that are final already (the patch's own nodes and
// nodes of earlier layers of the same patch), weighted by inverse squared
// distance. Neighbouring layer nodes then move alike, so the layer follows the
// boundary's shape; copying one boundary node's displacement each (the first
// version) sheared the tets between layer nodes that copied different nodes:
// a bent membrane inverted tets at a sixth of the amplitude RigidLayers 0 took.
struct LayerFront
{
  const TetMesh& Mesh;
  const NodeLists& Neighbours;
  const std::vector<Index>& Patch; ///< per node: its patch (kNoIndex: none yet)
  const std::vector<char>& Reached; ///< per node: 1 an earlier layer, 2 this one
};

Vec3 Blend(const LayerFront& front, const std::vector<Vec3>& displacement, Index w)
{
  const TetMesh& mesh = front.Mesh;
  const NodeLists& neighbours = front.Neighbours;
  const std::vector<Index>& patch = front.Patch;
  const std::vector<char>& reached = front.Reached;
  Vec3 sum = { 0, 0, 0 };
  double weights = 0.0;
  for (const Index* u = neighbours.begin(w); u != neighbours.end(w); ++u)
  {
    if (patch[*u] != patch[w] || reached[*u] == 2) // another patch, or this layer
    {
      continue;
    }
    const double weight = 1.0 / Norm2(mesh.Point(*u) - mesh.Point(w));
    sum = sum + weight * displacement[*u];
    weights += weight;
  }
  return (1.0 / weights) * sum;
}
} // namespace

namespace
{
// Edges from every node to the nearest prescribed node that does not move
// (breadth-first through free nodes), up to `most` (farther: most + 1).
std::vector<int> LayersToFixedBoundary(
  const NodeLists& neighbours, const std::vector<char>& prescribed, const std::vector<Vec3>& displacement, int most)
{
  const Index n = static_cast<Index>(prescribed.size());
  std::vector<int> layers(n, most + 1);
  std::vector<Index> frontier, next;
  for (Index v = 0; v < n; ++v)
  {
    if (prescribed[v] && !Moving(displacement[v]))
    {
      layers[v] = 0;
      frontier.push_back(v);
    }
  }
  for (int layer = 1; layer <= most && !frontier.empty(); ++layer)
  {
    next.clear();
    for (Index v : frontier)
    {
      for (const Index* w = neighbours.begin(v); w != neighbours.end(v); ++w)
      {
        if (!prescribed[*w] && layers[*w] > layer)
        {
          layers[*w] = layer;
          next.push_back(*w);
        }
      }
    }
    frontier.swap(next);
  }
  return layers;
}

// The moving boundary's patches (its components, found in node order, so
// patch p's smallest node is smaller than patch p+1's): `patch` per node,
// and per patch its rigid fit and whether it moves rigidly.
struct MovingPatches
{
  std::vector<Index> Patch;
  std::vector<RigidMotion> Motions;
  std::vector<char> Rigid;

  MovingPatches(const TetMesh& mesh, const NodeLists& neighbours, const std::vector<char>& prescribed,
    const std::vector<Vec3>& displacement)
    : Patch(mesh.NumberOfPoints(), kNoIndex)
  {
    std::vector<Index> stack, members;
    for (Index seed = 0; seed < mesh.NumberOfPoints(); ++seed)
    {
      if (!prescribed[seed] || this->Patch[seed] != kNoIndex || !Moving(displacement[seed]))
      {
        continue;
      }
      const Index id = static_cast<Index>(this->Motions.size());
      members.clear();
      stack.assign(1, seed);
      this->Patch[seed] = id;
      while (!stack.empty())
      {
        const Index v = stack.back();
        stack.pop_back();
        members.push_back(v);
        for (const Index* w = neighbours.begin(v); w != neighbours.end(v); ++w)
        {
          if (prescribed[*w] && this->Patch[*w] == kNoIndex && Moving(displacement[*w]))
          {
            this->Patch[*w] = id;
            stack.push_back(*w);
          }
        }
      }
      this->Fit(mesh, members, displacement);
    }
  }

  // the rigid fit of one patch's motion, and whether it is rigid
  void Fit(const TetMesh& mesh, const std::vector<Index>& members, const std::vector<Vec3>& displacement)
  {
    std::vector<Vec3> x, d;
    Vec3 low = mesh.Point(members[0]), high = low;
    double largest = 0.0;
    for (Index v : members)
    {
      x.push_back(mesh.Point(v));
      d.push_back(displacement[v]);
      for (int a = 0; a < 3; ++a)
      {
        low[a] = std::min(low[a], mesh.Point(v)[a]);
        high[a] = std::max(high[a], mesh.Point(v)[a]);
      }
      largest = std::max(largest, Norm(displacement[v]));
    }
    double misfit = 0.0;
    this->Motions.push_back(FitRigidMotion(x, d, misfit));
    this->Rigid.push_back(misfit <= 1e-9 * Norm(high - low) + 1e-12 * largest);
  }
};
} // namespace

RigidLayersReport AddRigidLayers(const TetMesh& mesh, const NodeLists& neighbours, int layers,
  std::vector<char>& prescribed, std::vector<Vec3>& displacement)
{
  RigidLayersReport report;
  const Index n = mesh.NumberOfPoints();
  if (layers <= 0)
  {
    return report;
  }
  MovingPatches patches(mesh, neighbours, prescribed, displacement);
  std::vector<Index>& patch = patches.Patch;
  const std::vector<RigidMotion>& motions = patches.Motions;
  const std::vector<char>& rigid = patches.Rigid;
  report.Patches = static_cast<Index>(motions.size());
  report.RigidPatches = static_cast<Index>(std::count(rigid.begin(), rigid.end(), 1));

  // Breadth-first, one layer at a time through free nodes. `source` is the
  // prescribed node each reached node descends from.
  std::vector<Index> source(n, kNoIndex);
  std::vector<Index> frontier;
  for (Index v = 0; v < n; ++v)
  {
    if (patch[v] != kNoIndex)
    {
      source[v] = v;
      frontier.push_back(v);
    }
  }
  const std::vector<int> toFixed = LayersToFixedBoundary(neighbours, prescribed, displacement, 2 * layers);
  std::vector<Index> next;
  std::vector<char> reached(n, 0);
  for (int layer = 0; layer < layers && !frontier.empty(); ++layer)
  {
    next.clear();
    for (Index v : frontier)
    {
      for (const Index* w = neighbours.begin(v); w != neighbours.end(v); ++w)
      {
        if ((prescribed[*w] && !reached[*w]) || toFixed[*w] <= layer + 1)
        {
          continue; // the boundary itself, a node of an earlier layer, or half way to a fixed boundary
        }
        // Of the sources reaching a node in the same layer: the lower patch,
        // then the nearest source (a node takes the motion of the boundary
        // next to it, not of any node that happens to have a lower id),
        // then the lower id.
        const Index s = source[v];
        auto key = [&mesh, w](Index patchId, Index from) {
          return std::make_tuple(patchId, Norm2(mesh.Point(*w) - mesh.Point(from)), from);
        };
        if (!reached[*w])
        {
          reached[*w] = 2; // reached in this layer
          patch[*w] = patch[s];
          source[*w] = s;
          next.push_back(*w);
        }
        else if (reached[*w] == 2 && key(patch[s], s) < key(patch[*w], source[*w]))
        {
          patch[*w] = patch[s];
          source[*w] = s;
        }
      }
    }
    std::sort(next.begin(), next.end());
    for (Index w : next)
    {
      const Index p = patch[w];
      displacement[w] = rigid[p] ? motions[p].Displacement(mesh.Point(w)) : Blend({ mesh, neighbours, patch, reached }, displacement, w);
      ++report.LayerNodes;
    }
    for (Index w : next)
    {
      reached[w] = 1;
      prescribed[w] = 1; // so later layers do not come back to it
    }
    frontier.swap(next);
  }
  return report;
}
} // namespace localremesh
