#include "Motion/StiffnessAssembly.h"

#include "Motion/NodeOrdering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace localremesh
{
namespace
{
// Shape-function gradients and volume of a P1 tet; false for a flat one.
bool Gradients(const TetMesh& mesh, Index t, Vec3 (&g)[4], double& volume)
{
  Vec3 p[4];
  mesh.GetTetPoints(t, p);
  const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
  const double det = Dot(e1, Cross(e2, e3));
  volume = det / 6.0;
  if (det == 0.0 || !std::isfinite(det))
  {
    return false;
  }
  g[1] = (1.0 / det) * Cross(e2, e3);
  g[2] = (1.0 / det) * Cross(e3, e1);
  g[3] = (1.0 / det) * Cross(e1, e2);
  g[0] = { -(g[1][0] + g[2][0] + g[3][0]), -(g[1][1] + g[2][1] + g[3][1]), -(g[1][2] + g[2][2] + g[3][2]) };
  return std::isfinite(Norm2(g[0]) + Norm2(g[1]) + Norm2(g[2]) + Norm2(g[3]));
}

struct ElementGradients
{
  std::array<Vec3, 4> G; ///< of the shape functions of the tet's four nodes
  double Weight = 0.0;   ///< mu V times the stiffening factor; 0: flat (or dead)
};



// Each live tet's shape-function gradients and weight, once (a row would
// otherwise compute those of each of its tets, every tet four times); the
// flat ones (no weight) counted.
std::vector<ElementGradients> ElementWeights(const TetMesh& mesh, const PseudoElasticOptions& options, Index& flatTets)
{
  std::vector<ElementGradients> elements(static_cast<std::size_t>(mesh.NumberOfSlots()));
  RunParallel(options.ParallelFor, mesh.NumberOfSlots(), [&](std::int64_t first, std::int64_t last) {
    for (Index t = static_cast<Index>(first); t < static_cast<Index>(last); ++t)
    {
      Vec3 g[4];
      double volume;
      if (mesh.IsAlive(t) && Gradients(mesh, t, g, volume))
      {
        elements[t] = { { g[0], g[1], g[2], g[3] }, std::abs(volume) };
      }
    }
  });
  double meanVolume = 0.0;
  Index volumes = 0;
  flatTets = 0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    const double weight = elements[t].Weight;
    meanVolume += weight;
    volumes += weight > 0.0;
    flatTets += mesh.IsAlive(t) && !(weight > 0.0);
  }
  meanVolume = volumes ? meanVolume / volumes : 0.0;
  const double chi = options.StiffeningExponent;
  if (chi != 0.0)
  {
    for (ElementGradients& e : elements)
    {
      if (e.Weight > 0.0)
      {
        // capped, so that a nearly flat tet cannot overflow the weight
        e.Weight *= std::pow(std::min(meanVolume / e.Weight, 1e8), chi);
      }
    }
  }
  return elements;
}
} // namespace

std::vector<Index> FindFreeNodes(const NodeGraph& graph, const std::vector<char>& prescribed)
{
  std::vector<char> free(prescribed.size(), 0);
  for (Index v = 0; v < static_cast<Index>(prescribed.size()); ++v)
  {
    free[v] = !prescribed[v] && graph.Tets.Size(v) > 0;
  }
  return ReverseCuthillMcKee(graph.Neighbours, free);
}

// K_(ia),(jb) = mu V [ (g_i . g_j) delta_ab + g_i[b] g_j[a] ] (lambda = 0),
// mu = 1 times the stiffening factor. Assembled row by row (one free node's
// three rows at a time, from the tets around it): no two threads write the
// same entry, and no element matrices or triplets are stored (for a 1M-tet
// mesh those would take 2 GB); the prescribed columns go to the right side.
// Into A (`full`) and/or the CG's compact operator (`compact`).
StiffnessSystem AssembleStiffness(const TetMesh& mesh, const NodeGraph& graph, std::vector<Index> freeNodes,
  const std::vector<Vec3>& displacement, const PseudoElasticOptions& options, bool full, bool compact,
  Index& flatTets)
{
  StiffnessSystem system;
  system.FreeNodes = std::move(freeNodes);
  const NodeLists& tets = graph.Tets;
  const NodeLists& neighbours = graph.Neighbours;
  const Index free = static_cast<Index>(system.FreeNodes.size());
  std::vector<Index> freeIndex(mesh.NumberOfPoints(), kNoIndex);
  for (Index k = 0; k < free; ++k)
  {
    freeIndex[system.FreeNodes[k]] = k;
  }

  const std::vector<ElementGradients> elements = ElementWeights(mesh, options, flatTets);

  // Row k's columns: its free neighbours and itself, by free index (the
  // order of A's compressed columns), three scalar columns each.
  std::vector<std::int64_t> rowStart(static_cast<std::size_t>(free) + 1, 0);
  for (Index k = 0; k < free; ++k)
  {
    const Index v = system.FreeNodes[k];
    Index m = 1;
    for (const Index* w = neighbours.begin(v); w != neighbours.end(v); ++w)
    {
      m += freeIndex[*w] != kNoIndex;
    }
    rowStart[k + 1] = rowStart[k] + 9 * static_cast<std::int64_t>(m);
  }
  if ((full && rowStart[free] > std::numeric_limits<int>::max()) ||
    3 * static_cast<std::int64_t>(free) > std::numeric_limits<int>::max())
  {
    system.Error = "the stiffness matrix would have more than 2^31 entries";
    return system;
  }
  const int dofs = 3 * free;
  int* outer = nullptr;
  int* inner = nullptr;
  double* values = nullptr;
  if (full)
  {
    system.A.resize(dofs, dofs);
    system.A.resizeNonZeros(static_cast<Eigen::Index>(rowStart[free]));
    outer = system.A.outerIndexPtr();
    inner = system.A.innerIndexPtr();
    values = system.A.valuePtr();
    outer[dofs] = static_cast<int>(rowStart[free]);
  }
  CompactStiffness& op = system.Compact;
  if (compact)
  {
    op.Start.resize(static_cast<std::size_t>(free) + 1);
    for (Index k = 0; k <= free; ++k)
    {
      op.Start[k] = rowStart[k] / 9 - k; // (less the node itself)
    }
    op.Columns.resize(static_cast<std::size_t>(op.Start[free]));
    op.Blocks.resize(9 * static_cast<std::size_t>(op.Start[free]));
    op.Sums.resize(9 * static_cast<std::size_t>(free));
  }
  system.Diagonal.resize(static_cast<std::size_t>(dofs));
  system.b = Eigen::VectorXd::Zero(dofs);
  double* rhs = system.b.data();

  RunParallel(options.ParallelFor, free, [&](std::int64_t first, std::int64_t last) {
    std::vector<Index> columns; // free indices, sorted
    std::vector<double> row;    // per column node its 3x3 block, row-major
    for (Index k = static_cast<Index>(first); k < static_cast<Index>(last); ++k)
    {
      const Index v = system.FreeNodes[k];
      columns.clear();
      for (const Index* w = neighbours.begin(v); w != neighbours.end(v); ++w)
      {
        if (freeIndex[*w] != kNoIndex)
        {
          columns.push_back(freeIndex[*w]);
        }
      }
      std::sort(columns.begin(), columns.end());
      const auto own = std::upper_bound(columns.begin(), columns.end(), k);
      const std::int64_t self = own - columns.begin();
      columns.insert(own, k);
      const std::int64_t m = static_cast<std::int64_t>(columns.size());
      row.assign(static_cast<std::size_t>(9 * m), 0.0);
      for (const Index* t = tets.begin(v); t != tets.end(v); ++t)
      {
        const ElementGradients& e = elements[*t];
        if (!(e.Weight > 0.0))
        {
          continue;
        }
        const double weight = e.Weight;
        const std::array<Vec3, 4>& g = e.G;
        const Tet& nodes = mesh.Nodes(*t);
        const int i = static_cast<int>(std::find(nodes.begin(), nodes.end(), v) - nodes.begin());
        for (int j = 0; j < 4; ++j)
        {
          const double dot = Dot(g[i], g[j]);
          double K[3][3];
          for (int a = 0; a < 3; ++a)
          {
            for (int b = 0; b < 3; ++b)
            {
              K[a][b] = weight * ((a == b ? dot : 0.0) + g[i][b] * g[j][a]);
            }
          }
          const Index w = nodes[j];
          if (freeIndex[w] != kNoIndex)
          {
            double* block = row.data() + 9 * (std::lower_bound(columns.begin(), columns.end(), freeIndex[w]) - columns.begin());
            for (int a = 0; a < 3; ++a)
            {
              for (int b = 0; b < 3; ++b)
              {
                block[3 * a + b] += K[a][b];
              }
            }
          }
          else
          {
            for (int a = 0; a < 3; ++a)
            {
              rhs[3 * k + a] -= K[a][0] * displacement[w][0] + K[a][1] * displacement[w][1] + K[a][2] * displacement[w][2];
            }
          }
        }
      }
      for (int a = 0; a < 3; ++a)
      {
        system.Diagonal[3 * k + a] = row[9 * self + 4 * a];
      }
      if (full)
      {
        const std::int64_t base = rowStart[k];
        for (int a = 0; a < 3; ++a)
        {
          outer[3 * k + a] = static_cast<int>(base + 3 * m * a);
          for (std::int64_t p = 0; p < m; ++p)
          {
            for (int b = 0; b < 3; ++b)
            {
              inner[base + 3 * m * a + 3 * p + b] = 3 * columns[p] + b;
              values[base + 3 * m * a + 3 * p + b] = row[9 * p + 3 * a + b];
            }
          }
        }
      }
      if (compact)
      {
        std::int64_t q = op.Start[k];
        double* sums = op.Sums.data() + 9 * k;
        for (std::int64_t p = 0; p < m; ++p)
        {
          for (int c = 0; c < 9; ++c)
          {
            sums[c] += row[9 * p + c];
          }
          if (p != self)
          {
            op.Columns[q] = 3 * columns[p];
            std::copy(row.begin() + 9 * p, row.begin() + 9 * p + 9, op.Blocks.begin() + 9 * q);
            ++q;
          }
        }
      }
    }
  });
  // A node whose tets are all flat has no stiffness: no solver can place it.
  for (int r = 0; r < dofs; ++r)
  {
    if (!(system.Diagonal[r] > 0.0))
    {
      system.Error = "node " + std::to_string(system.FreeNodes[r / 3]) +
        " has no stiffness (all its tets are flat): it cannot be solved for";
      return system;
    }
  }
  return system;
}
} // namespace localremesh
