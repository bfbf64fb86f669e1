// One step of the loop with the motion inside (issue 21's sub-stepping): the
// step's boundary displacement applied in parts, the pseudo-elastic motion of
// §2.4 and then Local Remesh after each, so that a large step never has to
// move the mesh further than it can go without inverting tets.
#pragma once

#include "Motion/MeshMotion.h"
#include "Remesh/LocalRemesh.h"

namespace localremesh
{
/// Substeps: the parts are chosen as the step goes (below).
constexpr int kAutomaticSubsteps = 0;
/// The finest automatic part is 1/kMostSubsteps of the step; a fixed Substeps
/// may not exceed it either.
constexpr int kMostSubsteps = 16;

struct MoveAndRemeshOptions
{
  MeshMotionOptions Motion;
  LocalRemeshOptions Remesh;
  /// k > 0: k equal parts. kAutomaticSubsteps: the rest of the step solved
  /// for, and the part taken the largest of 1, 1/2, 1/4 ... of it (in
  /// sixteenths of the step) whose motion inverts no tet; measured on the
  /// oscillating sphere (docs/figures.md): at fast motion one part hands the
  /// remeshing hundreds of inverted tets (4x the cost, the node count
  /// drifting), and at slow motion automatic takes one part anyway.
  int Substeps = kAutomaticSubsteps;
};

/// A step's motion: which nodes it prescribes (per node) and their
/// displacement (per node, the step's whole motion; the free nodes' values
/// are ignored).
struct StepMotion
{
  const std::vector<char>& Prescribed;
  const std::vector<Vec3>& Displacement;
};

struct MoveAndRemeshReport
{
  LocalRemeshReport Remesh; ///< summed over the parts; Before: after the first move, After: the end
  int Substeps = 0;         ///< parts taken
  /// The first part's rigid layers and inversion count before, the last
  /// solve's convergence and residual; iterations, relaxed nodes and seconds
  /// summed over the parts.
  MeshMotionReport Motion;
  Index InvertedByMotion = 0; ///< tets the parts' moves inverted, summed (Local Remesh then untangles them)
  double MotionSeconds = 0;
};

/// Moves every prescribed node (nodes the remeshing creates are free) by its
/// displacement and remeshes after each part (the context's progress over
/// the whole step). The prescribed
/// nodes are locked (boundaries and interfaces), so they are never deleted
/// and end exactly at Point + displacement. `mesh` and `size` as for
/// RunLocalRemesh; the step's events in mesh.Events start with an identity
/// event (a node's own data) for every input node the motion moved, so that
/// they count as moved. A solve that fails stops the step: Solve says why and
/// the mesh is as the last part left it.
MoveAndRemeshReport MoveAndRemesh(TrackedMesh& mesh, std::vector<double>& size, const StepMotion& motion,
  const MoveAndRemeshOptions& options, const StageContext& context = {});
} // namespace localremesh
