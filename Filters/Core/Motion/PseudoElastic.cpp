#include "Motion/PseudoElastic.h"

#include "Base/Stopwatch.h"
#include "Motion/AlgebraicMultigrid.h"
#include "Motion/NodeGraph.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace localremesh
{
namespace
{
// Symmetric, so its compressed rows are also its compressed columns: the one
// layout serves CG and SimplicialLDLT (which wants column-major).
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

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

std::string Text(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

struct ElementGradients
{
  std::array<Vec3, 4> G; ///< of the shape functions of the tet's four nodes
  double Weight = 0.0;   ///< mu V times the stiffening factor; 0: flat (or dead)
};

struct LinearSystem
{
  SparseMatrix A;
  /// Per free node, the free index times 3 of each column node of its three
  /// rows (they share one list); node k's start at outer[3k] / 9.
  std::vector<int> BlockColumns;
  Eigen::VectorXd b;
  std::vector<Index> FreeNodes; ///< node of free index k
  std::string Error;
};

// K_(ia),(jb) = mu V [ (g_i . g_j) delta_ab + g_i[b] g_j[a] ] (lambda = 0),
// mu = 1 times the stiffening factor. Assembled row by row (one free node's
// three rows at a time, from the tets around it): no two threads write the
// same entry, and no element matrices or triplets are stored (for a 1M-tet
// mesh those would take 2 GB); the prescribed columns go to the right side.
LinearSystem Assemble(const TetMesh& mesh, const NodeGraph& graph, const std::vector<char>& prescribed,
  const std::vector<Vec3>& displacement, const PseudoElasticOptions& options, Index& flatTets)
{
  LinearSystem system;
  const Index n = mesh.NumberOfPoints();
  const NodeLists& tets = graph.Tets;
  const NodeLists& neighbours = graph.Neighbours;
  std::vector<Index> freeIndex(n, kNoIndex);
  for (Index v = 0; v < n; ++v)
  {
    if (!prescribed[v] && tets.Size(v) > 0)
    {
      freeIndex[v] = static_cast<Index>(system.FreeNodes.size());
      system.FreeNodes.push_back(v);
    }
  }
  const Index free = static_cast<Index>(system.FreeNodes.size());

  // Each live tet's shape-function gradients and weight, once (a row would
  // otherwise compute those of each of its tets, every tet four times).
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

  // Row k's columns: its free neighbours and itself, in node order (= free
  // index order), three scalar columns each.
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
  if (rowStart[free] > std::numeric_limits<int>::max() || 3 * static_cast<std::int64_t>(free) > std::numeric_limits<int>::max())
  {
    system.Error = "the stiffness matrix would have more than 2^31 entries";
    return system;
  }
  const int dofs = 3 * free;
  system.A.resize(dofs, dofs);
  system.A.resizeNonZeros(static_cast<Eigen::Index>(rowStart[free]));
  int* outer = system.A.outerIndexPtr();
  int* inner = system.A.innerIndexPtr();
  double* values = system.A.valuePtr();
  system.b = Eigen::VectorXd::Zero(dofs);
  double* rhs = system.b.data();
  outer[dofs] = static_cast<int>(rowStart[free]);
  system.BlockColumns.resize(static_cast<std::size_t>(rowStart[free] / 9));

  RunParallel(options.ParallelFor, free, [&](std::int64_t first, std::int64_t last) {
    std::vector<Index> columns; // node ids, sorted
    for (Index k = static_cast<Index>(first); k < static_cast<Index>(last); ++k)
    {
      const Index v = system.FreeNodes[k];
      columns.clear();
      for (const Index* w = neighbours.begin(v); w != neighbours.end(v); ++w)
      {
        if (freeIndex[*w] != kNoIndex)
        {
          columns.push_back(*w);
        }
      }
      columns.insert(std::upper_bound(columns.begin(), columns.end(), v), v);
      const std::int64_t m = static_cast<std::int64_t>(columns.size());
      const std::int64_t base = rowStart[k];
      for (std::int64_t p = 0; p < m; ++p)
      {
        system.BlockColumns[base / 9 + p] = 3 * freeIndex[columns[p]];
      }
      for (int a = 0; a < 3; ++a)
      {
        outer[3 * k + a] = static_cast<int>(base + 3 * m * a);
        for (std::int64_t p = 0; p < m; ++p)
        {
          for (int b = 0; b < 3; ++b)
          {
            inner[base + 3 * m * a + 3 * p + b] = 3 * freeIndex[columns[p]] + b;
            values[base + 3 * m * a + 3 * p + b] = 0.0;
          }
        }
      }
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
            const std::int64_t p = std::lower_bound(columns.begin(), columns.end(), w) - columns.begin();
            for (int a = 0; a < 3; ++a)
            {
              for (int b = 0; b < 3; ++b)
              {
                values[base + 3 * m * a + 3 * p + b] += K[a][b];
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
    }
  });
  // A node whose tets are all flat has no stiffness: no solver can place it.
  const Eigen::VectorXd diagonal = system.A.diagonal();
  for (int r = 0; r < dofs; ++r)
  {
    if (!(diagonal[r] > 0.0))
    {
      system.Error = "node " + std::to_string(system.FreeNodes[r / 3]) +
        " has no stiffness (all its tets are flat): it cannot be solved for";
      return system;
    }
  }
  return system;
}

double RelativeResidual(const LinearSystem& system, const Eigen::VectorXd& x)
{
  const double bNorm = system.b.norm();
  const double rNorm = (system.b - system.A * x).norm();
  return bNorm > 0.0 ? rNorm / bNorm : rNorm;
}

// y = A x, node by node in parallel: the three rows of a node share one list
// of column nodes (BlockColumns), read once for the three instead of one
// column index per entry (a third less memory traffic, which is what the
// product is bound by). The matrix is symmetric, so its column-major arrays
// read as rows; each row's sum runs in the order of its entries, as a
// row-by-row product would, the same on any number of threads.
void Multiply(const LinearSystem& system, const Eigen::VectorXd& x, Eigen::VectorXd& y,
  const PseudoElasticOptions& options)
{
  const SparseMatrix& A = system.A;
  const int* outer = A.outerIndexPtr();
  const double* values = A.valuePtr();
  const int* columns = system.BlockColumns.data();
  const double* in = x.data();
  double* out = y.data();
  RunParallel(options.ParallelFor, A.outerSize() / 3, [=](std::int64_t first, std::int64_t last) {
    for (std::int64_t k = first; k < last; ++k)
    {
      const std::int64_t base = outer[3 * k];
      const std::int64_t m = (outer[3 * k + 1] - base) / 3;
      const int* c = columns + base / 9;
      for (int a = 0; a < 3; ++a)
      {
        const double* v = values + base + 3 * m * a;
        double sum = 0.0;
        for (std::int64_t p = 0; p < m; ++p)
        {
          const double* xj = in + c[p];
          sum += v[3 * p] * xj[0];
          sum += v[3 * p + 1] * xj[1];
          sum += v[3 * p + 2] * xj[2];
        }
        out[3 * k + a] = sum;
      }
    }
  });
}

// Preconditioned CG: Eigen's ConjugateGradient step for step (same updates,
// same stopping test |r| < Tolerance |b|, same preconditioners), written out
// so that progress and abort are checked between iterations and the product
// runs in parallel. Calling Eigen's solver in chunks instead restarts the
// recurrence each time, which costs iterations.
template <typename Preconditioner>
void SolveCG(const LinearSystem& system, Eigen::VectorXd& x, const PseudoElasticOptions& options,
  PseudoElasticReport& report)
{
  const Stopwatch clock;
  Preconditioner precond;
  precond.compute(system.A);
  report.SetupSeconds = clock.Seconds();
  if (precond.info() != Eigen::Success)
  {
    report.Error = "the CG preconditioner could not be computed";
    return;
  }
  const Eigen::Index n = system.A.rows();
  Eigen::VectorXd residual(n), p(n), z(n), tmp(n);
  Multiply(system, x, tmp, options);
  residual = system.b - tmp;
  const double rhsNorm2 = system.b.squaredNorm();
  if (rhsNorm2 == 0.0)
  {
    x.setZero(); // no motion prescribed: none
    report.Converged = true;
    return;
  }
  const double threshold = std::max(options.Tolerance * options.Tolerance * rhsNorm2, std::numeric_limits<double>::min());
  double residualNorm2 = residual.squaredNorm();
  const double start = std::sqrt(residualNorm2 / rhsNorm2);
  if (residualNorm2 < threshold)
  {
    report.Converged = true;
    return;
  }
  p = precond.solve(residual);
  double absNew = residual.dot(p);
  const int most = std::max(1, options.MaxIterations);
  const int chunk = std::max(1, options.ChunkIterations);
  double shown = 0.0;
  while (report.Iterations < most)
  {
    Multiply(system, p, tmp, options);
    const double alpha = absNew / p.dot(tmp);
    x += alpha * p;
    residual -= alpha * tmp;
    ++report.Iterations;
    residualNorm2 = residual.squaredNorm();
    if (residualNorm2 < threshold)
    {
      report.Converged = true;
      return;
    }
    if (!std::isfinite(residualNorm2))
    {
      report.Error = "CG broke down (the stiffness matrix is not positive definite)";
      return;
    }
    z = precond.solve(residual);
    const double absOld = absNew;
    absNew = residual.dot(z);
    p = z + (absNew / absOld) * p;
    if (report.Iterations % chunk == 0 && options.Progress)
    {
      // progress: the share of the residual's decades to go that are done
      const double now = std::sqrt(residualNorm2 / rhsNorm2);
      if (start > options.Tolerance && now > 0.0)
      {
        shown = std::max(shown, std::min(1.0, std::log(start / now) / std::log(start / options.Tolerance)));
      }
      if (!options.Progress(0.2 + 0.8 * shown))
      {
        report.Aborted = true;
        return;
      }
    }
  }
}
}

PseudoElasticReport SolvePseudoElastic(const TetMesh& mesh, const std::vector<char>& prescribed,
  std::vector<Vec3>& displacement, const PseudoElasticOptions& options)
{
  return SolvePseudoElastic(mesh, NodeGraph(mesh), prescribed, displacement, options);
}

PseudoElasticReport SolvePseudoElastic(const TetMesh& mesh, const NodeGraph& graph,
  const std::vector<char>& prescribed, std::vector<Vec3>& displacement, const PseudoElasticOptions& options)
{
  PseudoElasticReport report;
  Stopwatch clock;
  LinearSystem system = Assemble(mesh, graph, prescribed, displacement, options, report.FlatTets);
  report.AssemblySeconds = clock.Lap();
  report.FreeNodes = static_cast<Index>(system.FreeNodes.size());
  if (!system.Error.empty())
  {
    report.Error = system.Error;
    return report;
  }
  if (system.FreeNodes.empty())
  {
    report.Converged = true; // nothing to solve
    return report;
  }
  if (options.Progress && !options.Progress(0.2))
  {
    report.Aborted = true;
    report.Error = "aborted";
    return report;
  }
  report.Used = options.Solver;
  if (report.Used == ElasticSolver::Automatic)
  {
    report.Used = report.FreeNodes < options.DirectBelow ? ElasticSolver::Direct : ElasticSolver::ConjugateGradient;
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * report.FreeNodes);
  if (options.WarmStart)
  {
    for (Index k = 0; k < report.FreeNodes; ++k)
    {
      for (int a = 0; a < 3; ++a)
      {
        const double value = displacement[system.FreeNodes[k]][a];
        x[3 * k + a] = std::isfinite(value) ? value : 0.0;
      }
    }
  }
  if (report.Used == ElasticSolver::Direct)
  {
    const Eigen::SimplicialLDLT<SparseMatrix> ldlt(system.A);
    report.SetupSeconds = clock.Lap();
    if (ldlt.info() != Eigen::Success)
    {
      report.Error = "the direct solver's factorisation failed (the stiffness matrix is singular)";
      return report;
    }
    x = ldlt.solve(system.b);
    report.SolveSeconds = clock.Lap();
    report.Residual = x.allFinite() ? RelativeResidual(system, x) : std::numeric_limits<double>::quiet_NaN();
    // a numerically singular system gives a finite but wrong answer
    report.Converged = report.Residual <= std::max(options.Tolerance, 1e-6);
    if (!report.Converged)
    {
      report.Error = "the direct solve left a relative residual of " + Text(report.Residual);
    }
  }
  else
  {
    report.Preconditioner = options.Preconditioner;
    if (report.Preconditioner == CGPreconditioner::Automatic)
    {
      report.Preconditioner = report.FreeNodes > options.MultigridAbove ? CGPreconditioner::Multigrid
                                                                        : CGPreconditioner::Diagonal;
    }
    clock.Lap();
    switch (report.Preconditioner)
    {
      case CGPreconditioner::Multigrid:
        SolveCG<AlgebraicMultigrid>(system, x, options, report);
        break;
      case CGPreconditioner::IncompleteCholesky:
        SolveCG<Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>(system, x, options, report);
        break;
      default:
        SolveCG<Eigen::DiagonalPreconditioner<double>>(system, x, options, report);
    }
    report.SolveSeconds = clock.Lap() - report.SetupSeconds;
    report.Residual = x.allFinite() ? RelativeResidual(system, x) : std::numeric_limits<double>::quiet_NaN();
    if (report.Aborted)
    {
      report.Error = "aborted";
    }
    else if (!report.Converged && report.Error.empty())
    {
      report.Error = "CG did not converge: relative residual " + Text(report.Residual) + " after " +
        std::to_string(report.Iterations) + " iterations (MaxIterations " + std::to_string(options.MaxIterations) +
        ", Tolerance " + Text(options.Tolerance) + ")";
    }
  }
  for (Index k = 0; k < report.FreeNodes; ++k)
  {
    displacement[system.FreeNodes[k]] = { x[3 * k], x[3 * k + 1], x[3 * k + 2] };
  }
  return report;
}
} // namespace localremesh
