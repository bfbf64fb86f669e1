// What is wrong with a stage's input, in the words both the ParaView filters
// and the API (InputError) use: one source for each message. Each returns the
// message, or an empty string when there is nothing wrong.
#pragma once

#include "Base/Vec3.h"
#include "Mesh/TetMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace localremesh
{
namespace api
{
/// NaN or infinite coordinates, or coordinates outside the range the quality
/// measures hold for (Quality/TetQuality.h).
std::string PointsProblem(const std::vector<Vec3>& points);
/// More points or cells than the core's 32-bit ids hold.
std::string SizeProblem(std::int64_t points, std::int64_t cells);
/// Cells referring to point ids outside [0, points).
std::string ConnectivityProblem(std::int64_t lowest, std::int64_t highest, std::int64_t points);
/// TetMesh::BuildAdjacency's problem as the stages say it.
std::string NotAMeshProblem(const std::string& problem);
std::string RegionArrayProblem(const std::string& name);

/// DisplacementArray: absent, not a point array, not 3 components, non-finite where prescribed.
std::string NoDisplacementArrayProblem(const std::string& name);
std::string DisplacementNotPointsProblem(const std::string& name);
std::string DisplacementComponentsProblem(const std::string& name, int components);
std::string DisplacementValuesProblem(const std::string& name, std::int64_t bad, std::int64_t first);
/// The check of a displacement array's values (one per node): a prescribed node
/// of no cell (`used` 0) with a non-finite value gets zero (nothing to move); a
/// prescribed node of a cell with one is the problem.
std::string CheckDisplacements(const std::string& name, const std::vector<char>& prescribed,
  const std::vector<char>& used, std::vector<Vec3>& displacement);

/// SizeArray: not a one-component point array, or a non-positive value at a node of a tet.
std::string SizeArrayProblem(const std::string& name);
std::string SizeValueProblem(const std::string& name, std::int64_t point);
/// The first node of a tet whose target `size` is not a positive number.
std::string CheckTargetSizes(const std::string& name, const TetMesh& mesh, const std::vector<double>& size);
/// SplitAbove below twice CollapseBelow.
std::string SizeBandProblem(double splitAbove, double collapseBelow);
} // namespace api
} // namespace localremesh
