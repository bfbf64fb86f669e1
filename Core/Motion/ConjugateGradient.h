// Preconditioned conjugate gradients for the pseudo-elastic system, on its
// compact operator (Motion/CompactStiffness.h).
#pragma once

#include "Motion/StiffnessAssembly.h"

#include <Eigen/Core>

#include <functional>

namespace localremesh
{
/// z = M^-1 r
using Precondition = std::function<void(const Eigen::VectorXd& r, Eigen::VectorXd& z)>;

/// CG from `x` (its start; the solution on return) with the options'
/// Tolerance, MaxIterations and ChunkIterations and the context's Progress and
/// ParallelFor; `precondition` empty: Jacobi.
/// Sets the report's Iterations, Converged, Aborted and Error.
void SolveCG(const StiffnessSystem& system, const Precondition& precondition, Eigen::VectorXd& x,
  const StageRun<PseudoElasticOptions>& run, PseudoElasticReport& report);

/// |b - Ax| / |b| of `x`, with A the operator the system holds (compact or full).
double RelativeResidual(const StiffnessSystem& system, const Eigen::VectorXd& x, const ParallelForFunction& parallelFor);
} // namespace localremesh
