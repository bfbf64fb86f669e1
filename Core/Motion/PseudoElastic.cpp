#include "Motion/PseudoElastic.h"

#include "Base/Stopwatch.h"
#include "Motion/AlgebraicMultigrid.h"
#include "Motion/ConjugateGradient.h"
#include "Motion/NodeGraph.h"
#include "Motion/StiffnessAssembly.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <limits>
#include <sstream>

namespace localremesh
{
namespace
{
std::string Text(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

// The preconditioner P's set-up from A, then CG with it.
template <typename P>
void SolveCGWith(const StiffnessSystem& system, Eigen::VectorXd& x, const StageRun<PseudoElasticOptions>& run,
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
  SolveCG(system, [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) { z = preconditioner.solve(r); }, x, run, report);
}
} // namespace

namespace
{
// The solver and (CG) preconditioner the options choose for this many free nodes.
void ChooseSolver(const PseudoElasticOptions& options, PseudoElasticReport& report)
{
  report.Used = options.Solver;
  if (report.Used == ElasticSolver::Automatic)
  {
    report.Used = report.FreeNodes < options.DirectBelow ? ElasticSolver::Direct : ElasticSolver::ConjugateGradient;
  }
  if (report.Used != ElasticSolver::Direct)
  {
    report.Preconditioner = options.Preconditioner;
    if (report.Preconditioner == CGPreconditioner::Automatic)
    {
      report.Preconditioner = report.FreeNodes > options.MultigridAbove ? CGPreconditioner::Multigrid
                                                                        : CGPreconditioner::Diagonal;
    }
  }
}

// The first guess: zero, or (WarmStart) the displacement's values at the free nodes.
Eigen::VectorXd StartingGuess(const StiffnessSystem& system, const std::vector<Vec3>& displacement, bool warm)
{
  const Index free = static_cast<Index>(system.FreeNodes.size());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * free);
  for (Index k = 0; k < free && warm; ++k)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double value = displacement[system.FreeNodes[k]][a];
      x[3 * k + a] = std::isfinite(value) ? value : 0.0;
    }
  }
  return x;
}

// The direct solve (LDL^T), checked by its residual; false when the
// factorisation fails (x as it was).
bool SolveDirect(const StiffnessSystem& system, Eigen::VectorXd& x, const StageRun<PseudoElasticOptions>& run,
  Stopwatch& clock, PseudoElasticReport& report)
{
  const PseudoElasticOptions& options = run.Options;
  const Eigen::SimplicialLDLT<SparseMatrix> ldlt(system.A);
  report.SetupSeconds = clock.Lap();
  if (ldlt.info() != Eigen::Success)
  {
    report.Error = "the direct solver's factorisation failed (the stiffness matrix is singular)";
    return false;
  }
  x = ldlt.solve(system.b);
  report.SolveSeconds = clock.Lap();
  report.Residual =
    x.allFinite() ? RelativeResidual(system, x, run.Context.ParallelFor) : std::numeric_limits<double>::quiet_NaN();
  // a numerically singular system gives a finite but wrong answer
  report.Converged = report.Residual <= std::max(options.Tolerance, 1e-6);
  if (!report.Converged)
  {
    report.Error = "the direct solve left a relative residual of " + Text(report.Residual);
  }
  return true;
}

// CG with the chosen preconditioner, and why it stopped when it did not converge.
void SolveIteratively(const StiffnessSystem& system, Eigen::VectorXd& x, const StageRun<PseudoElasticOptions>& run,
  Stopwatch& clock, PseudoElasticReport& report)
{
  const PseudoElasticOptions& options = run.Options;
  switch (report.Preconditioner)
  {
    case CGPreconditioner::Multigrid:
      SolveCGWith<AlgebraicMultigrid>(system, x, run, report);
      break;
    case CGPreconditioner::IncompleteCholesky:
      SolveCGWith<Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>>(system, x, run, report);
      break;
    default:
      SolveCG(system, nullptr, x, run, report);
  }
  report.SolveSeconds = clock.Lap() - report.SetupSeconds;
  report.Residual =
    x.allFinite() ? RelativeResidual(system, x, run.Context.ParallelFor) : std::numeric_limits<double>::quiet_NaN();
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
} // namespace

PseudoElasticReport SolvePseudoElastic(const TetMesh& mesh, const NodeGraph& graph, const std::vector<char>& prescribed,
  std::vector<Vec3>& displacement, const StageRun<PseudoElasticOptions>& run)
{
  const PseudoElasticOptions& options = run.Options;
  PseudoElasticReport report;
  Stopwatch clock;
  std::vector<Index> freeNodes = FindFreeNodes(graph, prescribed);
  report.FreeNodes = static_cast<Index>(freeNodes.size());
  ChooseSolver(options, report);
  const bool direct = report.Used == ElasticSolver::Direct;
  // A itself only for what factors it
  const bool full = direct || report.Preconditioner != CGPreconditioner::Diagonal;
  StiffnessSystem system =
    AssembleStiffness({ mesh, graph, displacement, options, run.Context }, std::move(freeNodes), { full, !direct });
  report.FlatTets = system.FlatTets;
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
  if (!run.Context.Continue(0.2))
  {
    report.Aborted = true;
    report.Error = "aborted";
    return report;
  }
  Eigen::VectorXd x = StartingGuess(system, displacement, options.WarmStart);
  if (direct && !SolveDirect(system, x, run, clock, report))
  {
    return report; // (the displacement as it was)
  }
  if (!direct)
  {
    SolveIteratively(system, x, run, clock, report);
  }
  for (Index k = 0; k < report.FreeNodes; ++k)
  {
    displacement[system.FreeNodes[k]] = { x[3 * k], x[3 * k + 1], x[3 * k + 2] };
  }
  return report;
}
} // namespace localremesh
