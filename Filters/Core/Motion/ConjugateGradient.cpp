#include "Motion/ConjugateGradient.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace localremesh
{
namespace
{
// vtkSMPTools' STDThread backend (VTK 9.2) starts its threads in every loop,
// about 0.1 ms (measured: a vtkSMPTools::For over 20k entries took 130 us on
// 2 threads, 37 us on one), and a CG iteration runs four loops: the short
// ones run on the calling thread. (The 140k-tet duct's 24k free nodes: the
// solve 0.14-0.17 s with the product on two threads, 0.17-0.19 s on one.)
constexpr std::int64_t kParallelNodes = 8192;
constexpr std::int64_t kParallelEntries = 1 << 18;
} // namespace

// Preconditioned CG (Eigen's ConjugateGradient's updates and stopping test
// |r| < Tolerance |b|), written out so that progress and abort are checked
// between iterations and every vector operation runs in parallel, fused into
// four loops an iteration (the product, p.Ap, the update with Jacobi's
// z = D^-1 r and the two dots, and p's), with sums the same on any number of
// threads. `precondition` empty: Jacobi. (Calling Eigen's solver in chunks
// instead restarts the recurrence each time, which costs iterations.)
void SolveCG(const StiffnessSystem& system, const Precondition& precondition, Eigen::VectorXd& x,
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

double RelativeResidual(const StiffnessSystem& system, const Eigen::VectorXd& x, const ParallelForFunction& parallelFor)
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
} // namespace localremesh
