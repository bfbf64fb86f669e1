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
std::vector<ElementGradients> ElementWeights(const ElasticProblem& problem, Index& flatTets)
{
  const TetMesh& mesh = problem.Mesh;
  const PseudoElasticOptions& options = problem.Options;
  std::vector<ElementGradients> elements(static_cast<std::size_t>(mesh.NumberOfSlots()));
  RunParallel(problem.Context.ParallelFor, mesh.NumberOfSlots(), [&](std::int64_t first, std::int64_t last) {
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

namespace
{
// K_(ia),(jb) = mu V [ (g_i . g_j) delta_ab + g_i[b] g_j[a] ] (lambda = 0),
// mu = 1 times the stiffening factor. Assembled row by row (one free node's
// three rows at a time, from the tets around it): no two threads write the
// same entry, and no element matrices or triplets are stored (for a 1M-tet
// mesh those would take 2 GB); the prescribed columns go to the right side.
class Assembler
{
public:
  Assembler(const ElasticProblem& problem, StiffnessSystem& system)
    : Mesh(problem.Mesh)
    , Graph(problem.Graph)
    , Displacement(problem.Displacement)
    , System(system)
    , Free(static_cast<Index>(system.FreeNodes.size()))
    , FreeIndex(problem.Mesh.NumberOfPoints(), kNoIndex)
  {
    for (Index k = 0; k < this->Free; ++k)
    {
      this->FreeIndex[system.FreeNodes[k]] = k;
    }
    this->Elements = ElementWeights(problem, system.FlatTets);
  }

  // Row k's columns: its free neighbours and itself, by free index (the order
  // of A's compressed columns), three scalar columns each; the storage of A
  // (`full`) and of the compact operator (`compact`) for them. False (Error
  // set) for a system too large for 32-bit indices.
  bool Allocate(bool full, bool compact)
  {
    const Index free = this->Free;
    this->RowStart.assign(static_cast<std::size_t>(free) + 1, 0);
    for (Index k = 0; k < free; ++k)
    {
      const Index v = this->System.FreeNodes[k];
      Index m = 1;
      for (const Index* w = this->Graph.Neighbours.begin(v); w != this->Graph.Neighbours.end(v); ++w)
      {
        m += this->FreeIndex[*w] != kNoIndex;
      }
      this->RowStart[k + 1] = this->RowStart[k] + 9 * static_cast<std::int64_t>(m);
    }
    if ((full && this->RowStart[free] > std::numeric_limits<int>::max()) ||
      3 * static_cast<std::int64_t>(free) > std::numeric_limits<int>::max())
    {
      this->System.Error = "the stiffness matrix would have more than 2^31 entries";
      return false;
    }
    const int dofs = 3 * free;
    this->Full = full;
    this->Compact = compact;
    if (full)
    {
      SparseMatrix& A = this->System.A;
      A.resize(dofs, dofs);
      A.resizeNonZeros(static_cast<Eigen::Index>(this->RowStart[free]));
      A.outerIndexPtr()[dofs] = static_cast<int>(this->RowStart[free]);
    }
    CompactStiffness& op = this->System.Compact;
    if (compact)
    {
      op.Start.resize(static_cast<std::size_t>(free) + 1);
      for (Index k = 0; k <= free; ++k)
      {
        op.Start[k] = this->RowStart[k] / 9 - k; // (less the node itself)
      }
      op.Columns.resize(static_cast<std::size_t>(op.Start[free]));
      op.Blocks.resize(9 * static_cast<std::size_t>(op.Start[free]));
      op.Sums.resize(9 * static_cast<std::size_t>(free));
    }
    this->System.Diagonal.resize(static_cast<std::size_t>(dofs));
    this->System.b = Eigen::VectorXd::Zero(dofs);
    return true;
  }

  // Rows first..last (one thread's).
  void Rows(Index first, Index last) const
  {
    std::vector<Index> columns; // free indices, sorted
    std::vector<double> row;    // per column node its 3x3 block, row-major
    for (Index k = first; k < last; ++k)
    {
      const std::int64_t self = this->Row(k, columns, row);
      for (int a = 0; a < 3; ++a)
      {
        this->System.Diagonal[3 * k + a] = row[9 * self + 4 * a];
      }
      if (this->Full)
      {
        this->WriteFull(k, columns, row);
      }
      if (this->Compact)
      {
        this->WriteCompact(k, columns, row, self);
      }
    }
  }

  // A node whose tets are all flat has no stiffness: no solver can place it.
  bool EveryNodeStiff() const
  {
    for (std::size_t r = 0; r < this->System.Diagonal.size(); ++r)
    {
      if (!(this->System.Diagonal[r] > 0.0))
      {
        this->System.Error = "node " + std::to_string(this->System.FreeNodes[r / 3]) +
          " has no stiffness (all its tets are flat): it cannot be solved for";
        return false;
      }
    }
    return true;
  }

private:
  // Row k's blocks (`columns` its free indices, `row` a 3x3 block each) and
  // its prescribed columns into the right side; the position of k itself.
  std::int64_t Row(Index k, std::vector<Index>& columns, std::vector<double>& row) const
  {
    const Index v = this->System.FreeNodes[k];
    columns.clear();
    for (const Index* w = this->Graph.Neighbours.begin(v); w != this->Graph.Neighbours.end(v); ++w)
    {
      if (this->FreeIndex[*w] != kNoIndex)
      {
        columns.push_back(this->FreeIndex[*w]);
      }
    }
    std::sort(columns.begin(), columns.end());
    const auto own = std::upper_bound(columns.begin(), columns.end(), k);
    const std::int64_t self = own - columns.begin();
    columns.insert(own, k);
    row.assign(9 * columns.size(), 0.0);
    double* rhs = this->System.b.data();
    for (const Index* t = this->Graph.Tets.begin(v); t != this->Graph.Tets.end(v); ++t)
    {
      const ElementGradients& e = this->Elements[*t];
      if (!(e.Weight > 0.0))
      {
        continue;
      }
      const double weight = e.Weight;
      const std::array<Vec3, 4>& g = e.G;
      const Tet& nodes = this->Mesh.Nodes(*t);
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
        if (this->FreeIndex[w] != kNoIndex)
        {
          double* block =
            row.data() + 9 * (std::lower_bound(columns.begin(), columns.end(), this->FreeIndex[w]) - columns.begin());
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
          const Vec3& d = this->Displacement[w];
          for (int a = 0; a < 3; ++a)
          {
            rhs[3 * k + a] -= K[a][0] * d[0] + K[a][1] * d[1] + K[a][2] * d[2];
          }
        }
      }
    }
    return self;
  }

  void WriteFull(Index k, const std::vector<Index>& columns, const std::vector<double>& row) const
  {
    int* outer = this->System.A.outerIndexPtr();
    int* inner = this->System.A.innerIndexPtr();
    double* values = this->System.A.valuePtr();
    const std::int64_t base = this->RowStart[k], m = static_cast<std::int64_t>(columns.size());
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

  void WriteCompact(Index k, const std::vector<Index>& columns, const std::vector<double>& row, std::int64_t self) const
  {
    CompactStiffness& op = this->System.Compact;
    std::int64_t q = op.Start[k];
    double* sums = op.Sums.data() + 9 * k;
    for (std::int64_t p = 0; p < static_cast<std::int64_t>(columns.size()); ++p)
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

  const TetMesh& Mesh;
  const NodeGraph& Graph;
  const std::vector<Vec3>& Displacement;
  StiffnessSystem& System;
  const Index Free;
  std::vector<Index> FreeIndex; ///< per node: its free index, kNoIndex for a prescribed one
  std::vector<ElementGradients> Elements;
  std::vector<std::int64_t> RowStart; ///< per free node: its first entry in A
  bool Full = false, Compact = false;
};
} // namespace

StiffnessSystem AssembleStiffness(const ElasticProblem& problem, std::vector<Index> freeNodes, StiffnessStorage storage)
{
  StiffnessSystem system;
  system.FreeNodes = std::move(freeNodes);
  Assembler assembler(problem, system);
  if (!assembler.Allocate(storage.Matrix, storage.Compact))
  {
    return system;
  }
  RunParallel(problem.Context.ParallelFor, static_cast<std::int64_t>(system.FreeNodes.size()),
    [&](std::int64_t first, std::int64_t last) { assembler.Rows(static_cast<Index>(first), static_cast<Index>(last)); });
  assembler.EveryNodeStiff();
  return system;
}
} // namespace localremesh
