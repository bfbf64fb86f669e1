// What a reconnection sweep knows between runs (issue: tets that cannot gain
// cost nothing). Within a run a tet looked at with nothing to gain is not
// looked at again until a change reaches one of its nodes; between runs the
// same holds by a key of the tet's neighbourhood: the coordinates and regions
// of the tets around its four nodes (itself included) and the options that
// decide what a change may be. The filter writes the keys of the tets it left
// with nothing to gain as a cell array; the next run, on a mesh where the key
// of such a tet is the same, does not look at it until a change reaches it.
#pragma once

#include "Base/ParallelFor.h"
#include "Mesh/StageContext.h"
#include "Mesh/TrackedMesh.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
struct ReconnectionOptions;
struct ReconnectionReport;

/// The options' part of every key: what decides whether a change helps
/// (objective, ring size, multi-face removal and its size, minimum
/// improvement), not the thresholds (a tet with nothing to gain has nothing
/// at any threshold).
std::uint64_t SweepOptionsKey(const ReconnectionOptions& options);

/// The key of every live slot's neighbourhood (0 never: it means none);
/// `mesh` needs no adjacency. Bit-identical coordinates and the same tets
/// around each node give the same key; any change gives another (but for a
/// 64-bit collision).
std::vector<std::uint64_t> NeighbourhoodKeys(const TetMesh& mesh, const std::vector<std::int64_t>& region,
  std::uint64_t optionsKey, const ParallelForFunction& parallelFor);

/// Whether a sweep with `options` would change nothing: no tet inverted or
/// flat, and every tet below the top threshold remembered (the context's
/// SweepMemory, per slot) with the key it has now. Then fills the report as
/// that sweep would (the same before and after, no change); false as soon as
/// one tet is not so (the report then unfilled), or without a memory. For
/// skipping the adjacency and the rest of a run; `mesh` needs none.
bool NothingToGain(const TrackedMesh& mesh, const ReconnectionOptions& options, const StageContext& context,
  ReconnectionReport& report);
} // namespace localremesh
