// Between the API's ArrayMesh and the core's TetMesh (what the filters'
// vtkLocalRemeshConversion does for a vtkUnstructuredGrid of tets): the mesh in,
// checked with the filters' words, and an edited mesh out with its data.
#pragma once

#include "Api/ArrayMesh.h"
#include "Mesh/TrackedMesh.h"

#include <string>
#include <vector>

namespace localremesh
{
namespace api
{
/// The tets of `mesh` as a tracked core mesh (with its adjacency unless
/// `adjacency` is false; StartTracking done), regions from the cell array
/// `regionArray` when named, else from mesh.Regions. Throws InputError.
TrackedMesh ToCore(const ArrayMesh& mesh, const std::string& regionArray, bool adjacency = true);
/// The adjacency of a mesh ToCore made without. Throws InputError.
void BuildAdjacency(TrackedMesh& in);

/// The tets of `out` from the edited mesh, as the filters' WriteCells: the
/// input's tets the edit left, in order, then the new ones, which take the cell
/// data (region, sweep memory) of their Origin; `pointMap` (optional) gives
/// the output id of every node. Returns the slot of each output tet.
std::vector<Index> WriteTets(const ArrayMesh& input, const TrackedMesh& in, const std::vector<Index>* pointMap,
  ArrayMesh& out);
/// The memory per slot as the output's, per tet (`slots`: WriteTets').
void WriteSweepMemory(const std::vector<std::uint64_t>& memory, const std::vector<Index>& slots, ArrayMesh& out);

/// The output of an edit, as WriteEditedMesh writes the filters': the input's
/// nodes that were not deleted (same order, bit for bit unless moved), then
/// the new nodes still in use; point data of new and moved nodes from the
/// events replayed in order; NodeOrigin and OriginalPointId; the input's tets
/// the edit left, in order, then the new ones with the cell data of their
/// origin; RepairType (their Kind); the sweep memory when given. `coreNodes`
/// (optional) gets the core node of each output point.
ArrayMesh WriteEdited(const ArrayMesh& input, const TrackedMesh& in, NodeCounts& nodes,
  std::vector<Index>* coreNodes = nullptr, const std::vector<std::uint64_t>* memory = nullptr);
/// What WriteEdited gives for an edit that changed nothing.
ArrayMesh WriteUnchanged(const ArrayMesh& input);
} // namespace api
} // namespace localremesh
