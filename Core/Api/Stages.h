// The five stages of the ParaView plugin as plain functions on an ArrayMesh
// (Api/ArrayMesh.h): the same core, options and defaults as the filters
// (their properties are these structs' fields), the same output arrays and the
// same summary, bit for bit (tested against the filters). Each returns a new
// mesh; bad input throws InputError with the filter's words.
//
// The filters' MPI seams, ghost cells and non-tet cells are the filters' own:
// here a mesh is the tets of one process.
#pragma once

#include "Api/ArrayMesh.h"
#include "Motion/MeshMotion.h"
#include "Mesh/MeshInvariants.h"
#include "Quality/DegenerateClassification.h"
#include "Reconnect/Reconnection.h"
#include "Remesh/LocalRemesh.h"
#include "Remesh/MoveAndRemesh.h"
#include "Repair/DegenerateRemoval.h"

#include <string>

namespace localremesh
{
namespace api
{
/// Threads every stage runs on (0: every core). The results do not depend on it.
struct Threads
{
  int Count = 0;
};

/// Compute EE/NE Quality: the cell arrays of every measure (Quality/TetQuality.h's
/// names), DegenerateType, NFReal and EECrossing; the summary's type counts,
/// each measure's statistics and the thresholds.
LOCALREMESH_API ArrayMesh ComputeQuality(const ArrayMesh& mesh, const ClassificationThresholds& thresholds = {});

/// Reconnect (DP Flips), with its sweep memory (the cell array SweepMemory) read and written.
struct ReconnectOptions
{
  ReconnectionOptions Reconnection;
  std::string RegionArray; ///< a cell array naming the regions (empty: ArrayMesh::Regions)
  Threads Parallel;
};
LOCALREMESH_API ArrayMesh Reconnect(const ArrayMesh& mesh, const ReconnectOptions& options = {});

/// Remove Degenerate Tets.
struct RemoveOptions
{
  DegenerateRemovalOptions Removal;
  std::string RegionArray;
  Threads Parallel;
};
LOCALREMESH_API ArrayMesh RemoveDegenerateTets(const ArrayMesh& mesh, const RemoveOptions& options = {});

/// Pseudo-Elastic Deform: the nodes moved by the point array Displacement
/// (prescribed on the boundary and interfaces; the free nodes' values the
/// solve's start with WarmStart), the point array MeshDisplacement added.
struct DeformOptions
{
  std::string Displacement = "Displacement";
  MeshMotionOptions Motion;
  std::string RegionArray;
  Threads Parallel;
};
LOCALREMESH_API ArrayMesh PseudoElasticDeform(const ArrayMesh& mesh, const DeformOptions& options = {});

/// Local Remesh: the target size from SizeArray, else the carried TargetSize
/// (unless SizeFromMesh), else the mesh's own (MeshSizes); with
/// DisplacementArray the motion inside, in Substeps parts.
struct RemeshOptions
{
  LocalRemeshOptions Remesh;
  std::string SizeArray;
  bool SizeFromMesh = false;
  std::string DisplacementArray;
  MoveAndRemeshOptions Motion; ///< with DisplacementArray (its Remesh is Remesh above)
  std::string RegionArray;
  Threads Parallel;
};
LOCALREMESH_API ArrayMesh LocalRemesh(const ArrayMesh& mesh, const RemeshOptions& options = {});
/// Check Mesh Invariants: the promises every stage keeps (Mesh/MeshInvariants.h),
/// between a stage's input and its output: conforming, no tet newly inverted,
/// the volume kept, the boundary and interfaces identical, unchanged nodes
/// bit for bit (the output's OriginalPointId maps its nodes to the input's;
/// without it node i is node i), every point and cell array carried.
struct InvariantOptions
{
  std::string RegionArray;
  std::string OriginalPointIdArray = "OriginalPointId";
  bool AllowMovedNodes = false;
  double VolumeTolerance = kDefaultVolumeTolerance;
  bool PlanarPatchesMayChange = false; ///< InvariantRules'
};
struct InvariantCheck
{
  std::vector<std::string> Violations; ///< empty: every invariant holds
  InvariantReport Report;
  bool Passed() const { return this->Violations.empty(); }
};
LOCALREMESH_API InvariantCheck CheckInvariants(
  const ArrayMesh& before, const ArrayMesh& after, const InvariantOptions& options = {});
} // namespace api
} // namespace localremesh
