// §2.4 end to end: the rigid layers next to moving boundaries, then the
// pseudo-elastic solve for the rest, and what the motion did to the tets.
#pragma once

#include "Mesh/MeshLocks.h"
#include "Motion/MotionReach.h"
#include "Motion/PseudoElastic.h"
#include "Motion/Relaxation.h"
#include "Motion/RigidLayers.h"

namespace localremesh
{
struct MeshMotionOptions
{
  int RigidLayers = 2; ///< element layers moving with each moving boundary (0: none)
  /// The solve's reach, times the moving boundary's extent (Motion/MotionReach.h; 0: the whole domain).
  double Reach = 0.0;
  PseudoElasticOptions Solve;
  RelaxationOptions Relaxation; ///< after the solve, of the free nodes outside the rigid layers
};

struct MeshMotionReport
{
  RigidLayersReport Layers;
  MotionReachReport Reach;
  PseudoElasticReport Solve;
  RelaxationReport Relaxation;
  Index InvertedBefore = 0, InvertedAfter = 0; ///< tets with Orient3D <= 0
  /// Wall-clock seconds of the node graph, the rigid layers, the relaxation
  /// and the two inversion counts (the solve's are in Solve).
  double GraphSeconds = 0.0, LayersSeconds = 0.0, RelaxationSeconds = 0.0, CheckSeconds = 0.0;
};

/// The nodes whose motion is given: those on locked faces (boundary, region
/// interfaces, faces next to non-tet cells) and those in no tet.
std::vector<char> PrescribedNodes(const TetMesh& mesh, const MeshLocks& locks);

/// `displacement` (one per node) holds the prescribed nodes' motion (and, with
/// WarmStart, a start for the others); on return, every node's. The mesh is
/// not changed: the moved node v is at Point(v) + displacement[v].
MeshMotionReport MoveMesh(const TetMesh& mesh, std::vector<char> prescribed, std::vector<Vec3>& displacement,
  const MeshMotionOptions& options, const StageContext& context = {});

/// Adds a later motion's report to `sum` (a step's motion in parts): the
/// first part's layers and InvertedBefore stay, the later part's solve
/// outcome and InvertedAfter replace; counts and seconds add up.
void Accumulate(MeshMotionReport& sum, const MeshMotionReport& part);

/// Point(v) + displacement[v], component by component in double (prescribed
/// nodes land exactly on their target).
Vec3 MovedPoint(const TetMesh& mesh, const std::vector<Vec3>& displacement, Index v);

/// Live tets with non-positive volume (exact Orient3D) at the moved points.
Index CountInvertedTets(const TetMesh& mesh, const std::vector<Vec3>* displacement,
  const ParallelForFunction& parallelFor = {});
} // namespace localremesh
