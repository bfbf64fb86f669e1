// Whether tets form a conforming mesh at their faces: no face is shared by more
// than two tets (the other stages refuse such input when they build the
// adjacency; the quality stage, which needs none, warns).
#pragma once

#include "Base/ParallelFor.h"
#include "Mesh/TetMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace localremesh
{
struct OverSharedFaces
{
  std::int64_t Count = 0;    ///< faces shared by three or more tets
  FaceKeyType First{};       ///< the lowest of them (FaceKey form; when Count > 0)
  Index FirstTet = kNoIndex; ///< the lowest tet that has it
  int FirstShares = 0;       ///< how many tets share it
};

/// The words every stage uses for a tet that repeats a node and for a face of
/// three or more tets (`tet`: how the user knows it, e.g. "cell 12").
std::string RepeatedNodeProblem(const std::string& tet, Index node);
std::string OverSharedFaceProblem(const FaceKeyType& face, const std::string& tet, std::int64_t tets);

/// The faces of `tets` (node ids below numberOfPoints, four distinct each)
/// shared by three or more of them: bucketed by their smallest node, each
/// bucket matched on its own (through parallelFor when set).
OverSharedFaces FindOverSharedFaces(
  const std::vector<Tet>& tets, Index numberOfPoints, const ParallelForFunction& parallelFor = {});
} // namespace localremesh
