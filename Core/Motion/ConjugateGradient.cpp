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

namespace
{
// The vectors of one CG solve and its fused loops (see SolveCG).
class CGState
{
public:
  CGState(const StiffnessSystem& system, const Precondition& precondition, Eigen::VectorXd& x,
    const ParallelForFunction& parallelFor)
    : System(system)
    , Preconditioner(precondition)
    , X(x)
    , ParallelFor(parallelFor)
    , N(system.Compact.Rows())
    , R(N)
    , P(N)
    , Z(N)
    , Q(N)
  {
    system.Compact.Multiply(x.data(), this->Q.data(), parallelFor, kParallelNodes);
    this->R = system.b - this->Q;
    this->P.setZero();
  }

  // x += alpha p, r -= alpha q; r.r, and with Jacobi z = D^-1 r and r.z
  std::array<double, 2> Update(double alpha)
  {
    const double* d = this->System.Diagonal.data();
    const bool jacobi = !this->Preconditioner;
    return ParallelSums<2>(this->ParallelFor, this->N, [&, alpha](std::int64_t first, std::int64_t last) {
      std::array<double, 2> sums{};
      for (std::int64_t i = first; i < last; ++i)
      {
        this->X[i] += alpha * this->P[i];
        this->R[i] -= alpha * this->Q[i];
        sums[0] += this->R[i] * this->R[i];
        if (jacobi)
        {
          this->Z[i] = this->R[i] / d[i];
          sums[1] += this->R[i] * this->Z[i];
        }
      }
      return sums;
    }, kParallelEntries);
  }

  double Dot(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const
  {
    return ParallelSums<1>(this->ParallelFor, this->N, [&](std::int64_t first, std::int64_t last) {
      return std::array<double, 1>{ u.segment(first, last - first).dot(v.segment(first, last - first)) };
    }, kParallelEntries)[0];
  }

  // z = M^-1 r for a preconditioner other than Jacobi (which the update
  // applies); returns r.r and r.z
  std::array<double, 2> ApplyPreconditioner(std::array<double, 2> sums)
  {
    if (this->Preconditioner)
    {
      this->Preconditioner(this->R, this->Z);
      sums[1] = this->Dot(this->R, this->Z);
    }
    return sums;
  }

  // q = A p; the step length for r.z `rz`
  double Alpha(double rz)
  {
    this->System.Compact.Multiply(this->P.data(), this->Q.data(), this->ParallelFor, kParallelNodes);
    return rz / this->Dot(this->P, this->Q);
  }

  // p = z + beta p
  void NextDirection(double beta)
  {
    RunParallel(this->ParallelFor, this->N, [&, beta](std::int64_t first, std::int64_t last) {
      this->P.segment(first, last - first) = this->Z.segment(first, last - first) + beta * this->P.segment(first, last - first);
    }, kParallelEntries);
  }

  void StartDirection() { this->P = this->Z; }

private:
  const StiffnessSystem& System;
  const Precondition& Preconditioner;
  Eigen::VectorXd& X;
  const ParallelForFunction& ParallelFor;
  const std::int64_t N;
  Eigen::VectorXd R, P, Z, Q;
};

// Progress every ChunkIterations: the share of the residual's decades to go
// that are done (`start`, `now`: relative residuals); false once aborted.
bool ShowProgress(const StageRun<PseudoElasticOptions>& run, double start, double now, double& shown)
{
  const PseudoElasticOptions& options = run.Options;
  if (start > options.Tolerance && now > 0.0)
  {
    shown = std::max(shown, std::min(1.0, std::log(start / now) / std::log(start / options.Tolerance)));
  }
  return run.Context.Continue(0.2 + 0.8 * shown);
}
} // namespace

// Preconditioned CG (Eigen's ConjugateGradient's updates and stopping test
// |r| < Tolerance |b|), written out so that progress and abort are checked
// between iterations and every vector operation runs in parallel, fused into
// four loops an iteration (the product, p.Ap, the update with Jacobi's
// z = D^-1 r and the two dots, and p's), with sums the same on any number of
// threads. `precondition` empty: Jacobi. (Calling Eigen's solver in chunks
// instead restarts the recurrence each time, which costs iterations.)
void SolveCG(const StiffnessSystem& system, const Precondition& precondition, Eigen::VectorXd& x,
  const StageRun<PseudoElasticOptions>& run, PseudoElasticReport& report)
{
  const PseudoElasticOptions& options = run.Options;
  CGState cg(system, precondition, x, run.Context.ParallelFor);
  const double rhsNorm2 = cg.Dot(system.b, system.b);
  if (rhsNorm2 == 0.0)
  {
    x.setZero(); // no motion prescribed: none
    report.Converged = true;
    return;
  }
  const double threshold = std::max(options.Tolerance * options.Tolerance * rhsNorm2, std::numeric_limits<double>::min());
  std::array<double, 2> sums = cg.ApplyPreconditioner(cg.Update(0.0)); // (alpha 0: the start's r.r, z and r.z)
  const double start = std::sqrt(sums[0] / rhsNorm2);
  if (sums[0] < threshold)
  {
    report.Converged = true;
    return;
  }
  cg.StartDirection();
  double rz = sums[1];
  const int most = std::max(1, options.MaxIterations);
  const int chunk = std::max(1, options.ChunkIterations);
  double shown = 0.0;
  while (report.Iterations < most)
  {
    sums = cg.Update(cg.Alpha(rz));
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
    sums = cg.ApplyPreconditioner(sums);
    const double beta = sums[1] / rz;
    rz = sums[1];
    cg.NextDirection(beta);
    if (report.Iterations % chunk == 0 && run.Context.Progress &&
      !ShowProgress(run, start, std::sqrt(sums[0] / rhsNorm2), shown))
    {
      report.Aborted = true;
      return;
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
