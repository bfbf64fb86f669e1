#include "Motion/PseudoElastic.h"

#include "Base/Stopwatch.h"
#include "Motion/AlgebraicMultigrid.h"
#include "Motion/CompactStiffness.h"
#include "Motion/NodeGraph.h"
#include "Motion/NodeOrdering.h"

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
  SparseMatrix A;           ///< only for the direct solve and the preconditioners that factor it
  CompactStiffness Compact; ///< only for CG: its operator
  std::vector<double> Diagonal;
  Eigen::VectorXd b;
  std::vector<Index> FreeNodes; ///< node of free index k
  std::string Error;
};

// The free nodes (not prescribed, with a tet), in the order of the unknowns.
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
LinearSystem Assemble(const TetMesh& mesh, const NodeGraph& graph, std::vector<Index> freeNodes,
  const std::vector<Vec3>& displacement, const PseudoElasticOptions& options, bool full, bool compact,
  Index& flatTets)
{
  LinearSystem system;
  system.FreeNodes = std::move(freeNodes);
  const NodeLists& tets = graph.Tets;
  const NodeLists& neighbours = graph.Neighbours;
  const Index free = static_cast<Index>(system.FreeNodes.size());
  std::vector<Index> freeIndex(mesh.NumberOfPoints(), kNoIndex);
  for (Index k = 0; k < free; ++k)
  {
    freeIndex[system.FreeNodes[k]] = k;
  }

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

// vtkSMPTools' STDThread backend (VTK 9.2) starts its threads in every loop,
// about 0.1 ms (measured: a vtkSMPTools::For over 20k entries took 130 us on
// 2 threads, 37 us on one), and a CG iteration runs four loops: the short
// ones run on the calling thread. (The 140k-tet duct's 24k free nodes: the
// solve 0.14-0.17 s with the product on two threads, 0.17-0.19 s on one.)
constexpr std::int64_t kParallelNodes = 8192;
constexpr std::int64_t kParallelEntries = 1 << 18;

using Precondition = std::function<void(const Eigen::VectorXd& r, Eigen::VectorXd& z)>;

// Preconditioned CG (Eigen's ConjugateGradient's updates and stopping test
// |r| < Tolerance |b|), written out so that progress and abort are checked
// between iterations and every vector operation runs in parallel, fused into
// four loops an iteration (the product, p.Ap, the update with Jacobi's
// z = D^-1 r and the two dots, and p's), with sums the same on any number of
// threads. `precondition` empty: Jacobi. (Calling Eigen's solver in chunks
// instead restarts the recurrence each time, which costs iterations.)
void SolveCG(const LinearSystem& system, const Precondition& precondition, Eigen::VectorXd& x,
  const PseudoElasticOptions& options, PseudoElasticReport& report)
{
  const ParallelForFunction& parallelFor = options.ParallelFor;
  const std::int64_t n = system.Compact.Rows();
  Eigen::VectorXd r(n), p(n), z(n), q(n);
  system.Compact.Multiply(x.data(), q.data(), parallelFor, kParallelNodes);
  r = system.b - q;
  const double* d = system.Diagonal.data();
  // x += alpha p, r -= alpha q; r.r, and with Jacobi z = D^-1 r and r.z
  const auto update = [&](double alpha) {
    return ParallelSums<2>(parallelFor, n, [&, alpha](std::int64_t first, std::int64_t last) {
      std::array<double, 2> sums{};
      for (std::int64_t i = first; i < last; ++i)
      {
        x[i] += alpha * p[i];
        r[i] -= alpha * q[i];
        sums[0] += r[i] * r[i];
        if (!precondition)
        {
          z[i] = r[i] / d[i];
          sums[1] += r[i] * z[i];
        }
      }
      return sums;
    }, kParallelEntries);
  };
  const auto dot = [&](const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
    return ParallelSums<1>(parallelFor, n, [&](std::int64_t first, std::int64_t last) {
      return std::array<double, 1>{ u.segment(first, last - first).dot(v.segment(first, last - first)) };
    }, kParallelEntries)[0];
  };
  // z = M^-1 r for a preconditioner other than Jacobi (which the update
  // applies); returns r.r and r.z
  const auto applyPreconditioner = [&](std::array<double, 2> sums) {
    if (precondition)
    {
      precondition(r, z);
      sums[1] = dot(r, z);
    }
    return sums;
  };
  const double rhsNorm2 = dot(system.b, system.b);
  if (rhsNorm2 == 0.0)
  {
    x.setZero(); // no motion prescribed: none
    report.Converged = true;
    return;
  }
  const double threshold = std::max(options.Tolerance * options.Tolerance * rhsNorm2, std::numeric_limits<double>::min());
  p.setZero();
  std::array<double, 2> sums = applyPreconditioner(update(0.0)); // (alpha 0: the start's r.r, z and r.z)
  const double start = std::sqrt(sums[0] / rhsNorm2);
  if (sums[0] < threshold)
  {
    report.Converged = true;
    return;
  }
  p = z;
  double rz = sums[1];
  const int most = std::max(1, options.MaxIterations);
  const int chunk = std::max(1, options.ChunkIterations);
  double shown = 0.0;
  while (report.Iterations < most)
  {
    system.Compact.Multiply(p.data(), q.data(), parallelFor, kParallelNodes);
    const double alpha = rz / dot(p, q);
    sums = update(alpha);
    ++report.Iterations;
    if (sums[0] < threshold)
    {
      report.Converged = true;
      return;
    }
    if (!std::isfinite(sums[0]))
    {
      report.Error = "CG broke down (the stiffness matrix is not positive definite)";
      return;
    }
    sums = applyPreconditioner(sums);
    const double beta = sums[1] / rz;
    rz = sums[1];
    RunParallel(parallelFor, n, [&, beta](std::int64_t first, std::int64_t last) {
      p.segment(first, last - first) = z.segment(first, last - first) + beta * p.segment(first, last - first);
    }, kParallelEntries);
    if (report.Iterations % chunk == 0 && options.Progress)
    {
      // progress: the share of the residual's decades to go that are done
      const double now = std::sqrt(sums[0] / rhsNorm2);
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

// The preconditioner P's set-up from A, then CG with it.
template <typename P>
void SolveCGWith(const LinearSystem& system, Eigen::VectorXd& x, const PseudoElasticOptions& options,
  PseudoElasticReport& report)
{
  const Stopwatch clock;
  P preconditioner;
  preconditioner.compute(system.A);
  report.SetupSeconds = clock.Seconds();
  if (preconditioner.info() != Eigen::Success)
  {
    report.Error = "the CG preconditioner could not be computed";
    return;
  }
  SolveCG(system, [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { z = preconditioner.solve(r); }, x, options, report);
}

double RelativeResidual(const LinearSystem& system, const Eigen::VectorXd& x, const ParallelForFunction& parallelFor)
{
  Eigen::VectorXd ax(x.size());
  if (system.Compact.Start.empty())
  {
    ax = system.A * x;
  }
  else
  {
    system.Compact.Multiply(x.data(), ax.data(), parallelFor, kParallelNodes);
  }
  const double bNorm = system.b.norm();
  const double rNorm = (system.b - ax).norm();
  return bNorm > 0.0 ? rNorm / bNorm : rNorm;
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
  std::vector<Index> freeNodes = FindFreeNodes(graph, prescribed);
  report.FreeNodes = static_cast<Index>(freeNodes.size());
  report.Used = options.Solver;
  if (report.Used == ElasticSolver::Automatic)
  {
    report.Used = report.FreeNodes < options.DirectBelow ? ElasticSolver::Direct : ElasticSolver::ConjugateGradient;
  }
  const bool direct = report.Used == ElasticSolver::Direct;
  if (!direct)
  {
    report.Preconditioner = options.Preconditioner;
    if (report.Preconditioner == CGPreconditioner::Automatic)
    {
      report.Preconditioner = report.FreeNodes > options.MultigridAbove ? CGPreconditioner::Multigrid
                                                                        : CGPreconditioner::Diagonal;
    }
  }
  // A itself only for what factors it
  const bool full = direct || report.Preconditioner != CGPreconditioner::Diagonal;
  LinearSystem system =
    Assemble(mesh, graph, std::move(freeNodes), displacement, options, full, !direct, report.FlatTets);
  report.AssemblySeconds = clock.Lap();
  if (!system.Error.empty())
  {
    report.Error = system.Error;
    return report;
  }
  if (system.FreeNodes.empty())
  {
    report.Converged = true; // nothing to solve
    report.Used = ElasticSolver::Automatic;
    report.Preconditioner = CGPreconditioner::Automatic;
    return report;
  }
  if (options.Progress && !options.Progress(0.2))
  {
    report.Aborted = true;
    report.Error = "aborted";
    return report;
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
  if (direct)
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
    report.Residual =
      x.allFinite() ? RelativeResidual(system, x, options.ParallelFor) : std::numeric_limits<double>::quiet_NaN();
    // a numerically singular system gives a finite but wrong answer
    report.Converged = report.Residual <= std::max(options.Tolerance, 1e-6);
    if (!report.Converged)
    {
      report.Error = "the direct solve left a relative residual of " + Text(report.Residual);
    }
  }
  else
  {
    switch (report.Preconditioner)
    {
      case CGPreconditioner::Multigrid:
        SolveCGWith<AlgebraicMultigrid>(system, x, options, report);
        break;
      case CGPreconditioner::IncompleteCholesky:
        SolveCGWith<Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>(system, x, options, report);
        break;
      default:
        SolveCG(system, nullptr, x, options, report);
    }
    report.SolveSeconds = clock.Lap() - report.SetupSeconds;
    report.Residual =
      x.allFinite() ? RelativeResidual(system, x, options.ParallelFor) : std::numeric_limits<double>::quiet_NaN();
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
