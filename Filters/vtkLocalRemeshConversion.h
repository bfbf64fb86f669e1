// Conversions between VTK data and the VTK-free core, shared by the filters.
#ifndef vtkLocalRemeshConversion_h
#define vtkLocalRemeshConversion_h

#include "Api/StageRecords.h"
#include "Base/ParallelFor.h"
#include "Base/Vec3.h"
#include "Mesh/MeshLocks.h"
#include "Mesh/TrackedMesh.h"
#include "Quality/QualityObjective.h"
#include "Repair/SurfaceBound.h"

#include "vtkType.h"

#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkPointSet;
class vtkUnsignedCharArray;
class vtkUnstructuredGrid;

namespace vtkLocalRemeshConversion
{
/// Copies the points as doubles. Returns false and describes the problem in
/// `error` when a coordinate is NaN or infinite.
bool CopyPoints(vtkPointSet* input, std::vector<localremesh::Vec3>& points, std::string& error);

/// Every cell's point ids are ids of the grid's points; otherwise false with
/// a description in `error` (so that no filter reads outside the points).
bool CheckConnectivity(vtkUnstructuredGrid* input, std::string& error);

/// A cell another piece owns (pvbatch on several ranks): its ghost flag
/// says it is a duplicate. `ghosts` may be null (no ghost array).
bool IsGhostCell(vtkUnsignedCharArray* ghosts, vtkIdType cell);

/// The tetrahedra of a grid as a core mesh, with what the locks need.
/// A grid's tets as a tracked core mesh (its regions, non-tet faces, and the
/// companions the stages keep up to date), with the input cell of each slot.
struct TetMeshInput : localremesh::TrackedMesh
{
  std::vector<localremesh::Index> CellOfTet; ///< input cell id of each tet slot
};

/// Builds the mesh and its adjacency from the tets that are not ghost cells;
/// ghost cells and non-tet cells lock the faces they share with it.
/// `regionArray` (null, empty or "(none)", the properties' none string, for
/// none) names
/// a one-component cell array whose value changes across region interfaces.
/// Returns false with a user-facing `error` for unusable input (NaN points, a
/// missing region array, non-manifold or duplicate tets).
/// `adjacency` false: without it (BuildAdjacency later, or never for a pass
/// that needs none).
bool ToTetMesh(vtkUnstructuredGrid* input, const char* regionArray, TetMeshInput& out, std::string& error,
  bool adjacency = true);
/// Why the tets of `input` (connectivity checked) do not form a mesh at their
/// faces, or empty: a tet with a repeated node, faces shared by three or more
/// tets. Cheaper than ToTetMesh with its adjacency (no copy of the points, the
/// faces matched in parallel), for a stage that needs no adjacency.
std::string ConformityProblem(vtkUnstructuredGrid* input);
/// The adjacency of a mesh ToTetMesh made without; false with a user-facing
/// `error` for tets that do not form a mesh.
bool BuildAdjacency(TetMeshInput& in, std::string& error);

/// `array` as a DisplacementArray: a point array of 3 components, or false
/// with a user-facing `error`.
bool IsDisplacementArray(vtkDataArray* array, int association, std::string& error);
/// The motion a displacement array gives: `prescribed` gets the nodes whose
/// motion it prescribes (localremesh::PrescribedNodes, and the nodes of
/// non-tet and ghost cells, which pass through as they are), `displacement`
/// every node's value (the free nodes' only a start). False with `error` when
/// a prescribed node of a cell has a NaN or infinite value.
bool ReadPrescribedMotion(vtkUnstructuredGrid* input, const TetMeshInput& in, vtkDataArray* array,
  std::vector<char>& prescribed, std::vector<localremesh::Vec3>& displacement, std::string& error);

/// The cell array of the reconnection sweep's memory (SweepMemory.h): per
/// cell, the key of the tet's neighbourhood when a sweep left it with nothing
/// to gain, 0 for none.
constexpr const char* kSweepMemory = "SweepMemory";
/// The input's memory per tet slot of `in` (empty without the array).
std::vector<std::uint64_t> ReadSweepMemory(vtkUnstructuredGrid* input, const TetMeshInput& in);
/// The memory per slot as the output's cell array (`cellSlots`: WriteCells').
void WriteSweepMemory(const std::vector<std::uint64_t>& memory, const std::vector<localremesh::Index>& cellSlots,
  vtkUnstructuredGrid* output);

/// The core's objective for the filters' Objective property (0 EAS, 1 SF, 2
/// NSR, 3 min sine: the values of localremesh::Objective, which every filter
/// header clamps to).
localremesh::Objective ObjectiveOf(int property);

/// The core's parallel loop run by vtkSMPTools::For, with the user's SMP backend.
localremesh::ParallelForFunction SMPParallelFor();
/// `stage` with vtkSMPTools' STDThread backend on every core when the
/// backend is the build's Sequential default (ParaView's Debian build: a
/// stage would otherwise run on one core), else with the user's backend. A
/// backend chosen by VTK_SMP_BACKEND_IN_USE is kept, Sequential too. (The
/// results are the same on any backend; tested.)
bool WithEveryCore(const std::function<bool()>& stage);
/// How many bodies SMPParallelFor runs at once (vtkSMPTools' threads).
int SMPParallelWidth();

/// The core's progress callback for `algorithm`: the fraction done goes to
/// UpdateProgress as 0-0.95 (the rest is writing the output), in whole percents
/// only (ParaView's progress handling is not free); false once the user aborts.
std::function<bool(double)> ProgressCallback(vtkAlgorithm* algorithm);

/// Writes the cells of `output` from the edited mesh: every non-tet cell and
/// every tet the edit left as it was, in input order, then the new tets, which
/// take the cell data of input cell CellOfTet[Origin[slot]]. Points and point
/// data are the caller's; `pointMap` (optional) gives the output id of every
/// node (stages that delete nodes renumber). `cellSlots` (optional) gets the
/// tet slot of each output cell (kNoIndex for the non-tet ones).
void WriteCells(vtkUnstructuredGrid* input, const TetMeshInput& in, vtkUnstructuredGrid* output,
  const std::vector<vtkIdType>* pointMap = nullptr, std::vector<localremesh::Index>* cellSlots = nullptr);

/// What writing an edited mesh did to the nodes.
using NodeChanges = localremesh::api::NodeCounts;

/// The output of a stage that creates, moves and deletes nodes: the input's
/// nodes that were not deleted (same order, bit for bit unless moved), then
/// the new nodes still in use; point data of new and moved nodes from the
/// tracked mesh's events replayed in order; point arrays NodeOrigin (0 kept,
/// 1 created, 2 moved) and OriginalPointId (-1 for new); cells as WriteCells,
/// and the cell array RepairType from its Kind (0 for untouched and non-tet
/// cells). `coreNodes` (optional) gets the core node of each output point;
/// `memory` (optional, per slot) is written as the cell array kSweepMemory.
/// The points have the input's type, or double with `doublePoints` (a stage
/// that moves the mesh: its nodes land where the motion put them).
NodeChanges WriteEditedMesh(vtkUnstructuredGrid* input, const TetMeshInput& in, vtkUnstructuredGrid* output,
  std::vector<localremesh::Index>* coreNodes = nullptr, const std::vector<std::uint64_t>* memory = nullptr,
  bool doublePoints = false);

/// The cell array kSurfaceBoundArray of `output`: the bound of each tet of
/// `bounded`, 0 on every other cell (`coreNodes`: WriteEditedMesh's, or empty
/// for an unchanged mesh).
void WriteSurfaceBounds(const std::vector<localremesh::BoundedTet>& bounded,
  const std::vector<localremesh::Index>& coreNodes, vtkUnstructuredGrid* output);

/// What WriteEditedMesh writes for an edit that changed nothing, without
/// rebuilding anything: the input as it is, and the arrays NodeOrigin (all
/// 0), OriginalPointId (the ids) and RepairType (all 0).
void WriteUnchangedMesh(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output);
}

#endif
