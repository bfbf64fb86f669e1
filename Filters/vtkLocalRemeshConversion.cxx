#include "vtkLocalRemeshConversion.h"

#include "Api/InputProblems.h"

#include "vtkLocalRemeshFieldData.h"

#include "Mesh/Conformity.h"
#include "Mesh/FaceBuckets.h"
#include "Motion/MeshMotion.h"
#include "Quality/TetQuality.h"

#include "vtkAlgorithm.h"
#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataObject.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkTypeUInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

#include <cmath>
#include <numeric>
#include <sstream>

namespace
{
/// Loops up to this long run one index per task (SMPParallelFor).
constexpr std::int64_t kOnePerTask = 256;
// Point data of every core node, input nodes first: the edits' events
// replayed in order, each node interpolated from its sources as they were then.
void ReplayPointData(vtkPointData* input, vtkIdType nodes,
  const std::vector<localremesh::PointEvent>& events, vtkPointData* work)
{
  work->CopyGlobalIdsOn(); // (off by default in copies: a node's global id is its own)
  work->CopyAllocate(input, nodes);
  vtkNew<vtkIdList> all;
  all->SetNumberOfIds(input->GetNumberOfTuples());
  std::iota(all->begin(), all->end(), vtkIdType(0));
  work->CopyData(input, all, all);
  for (int a = 0; a < work->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = work->GetAbstractArray(a);
    array->SetNumberOfTuples(nodes);
    vtkNew<vtkIdList> sources;
    for (const localremesh::PointEvent& e : events)
    {
      sources->SetNumberOfIds(e.Source.Size);
      for (int k = 0; k < e.Source.Size; ++k)
      {
        sources->SetId(k, e.Source.Nodes[k]);
      }
      double weights[4] = { e.Source.Weights[0], e.Source.Weights[1], e.Source.Weights[2], e.Source.Weights[3] };
      array->InterpolateTuple(e.Node, sources, array, weights);
    }
  }
}
} // namespace

namespace vtkLocalRemeshConversion
{
bool CopyPoints(vtkPointSet* input, std::vector<localremesh::Vec3>& points, std::string& error)
{
  points.resize(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    input->GetPoint(i, points[i].data());
  }
  error = localremesh::api::PointsProblem(points);
  return error.empty();
}

bool CheckConnectivity(vtkUnstructuredGrid* input, std::string& error)
{
  vtkCellArray* cells = input->GetCells();
  if (!cells || cells->GetNumberOfConnectivityIds() == 0)
  {
    return true;
  }
  double range[2];
  cells->GetConnectivityArray()->GetRange(range, 0);
  error = localremesh::api::ConnectivityProblem(vtkIdType(range[0]), vtkIdType(range[1]), input->GetNumberOfPoints());
  return error.empty();
}

bool IsGhostCell(vtkUnsignedCharArray* ghosts, vtkIdType cell)
{
  return ghosts && (ghosts->GetValue(cell) & vtkDataSetAttributes::DUPLICATECELL);
}

bool ToTetMesh(vtkUnstructuredGrid* input, const char* regionArray, TetMeshInput& out, std::string& error,
  bool adjacency)
{
  error = localremesh::api::SizeProblem(input->GetNumberOfPoints(), input->GetNumberOfCells());
  if (!error.empty())
  {
    return false;
  }
  std::vector<localremesh::Vec3> points;
  if (!CopyPoints(input, points, error) || !CheckConnectivity(input, error))
  {
    return false;
  }
  vtkDataArray* regions = nullptr;
  if (regionArray && *regionArray && std::string(regionArray) != "(none)")
  {
    regions = input->GetCellData()->GetArray(regionArray);
    if (!regions || regions->GetNumberOfComponents() != 1)
    {
      error = localremesh::api::RegionArrayProblem(regionArray);
      return false;
    }
  }

  std::vector<localremesh::Tet> tets;
  out = TetMeshInput();
  vtkNew<vtkGenericCell> cell;
  // Ghost cells belong to another piece (pvbatch on several ranks): they pass
  // through like non-tet cells, so the faces they share with this piece lock.
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  const vtkIdType numberOfCells = input->GetNumberOfCells();
  tets.reserve(numberOfCells);
  out.CellOfTet.reserve(numberOfCells);
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    const int type = input->GetCellType(c);
    const bool ghost = IsGhostCell(ghosts, c);
    if (type == VTK_TETRA && !ghost)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      input->GetCellPoints(c, npts, pts);
      tets.push_back({ static_cast<localremesh::Index>(pts[0]), static_cast<localremesh::Index>(pts[1]),
        static_cast<localremesh::Index>(pts[2]), static_cast<localremesh::Index>(pts[3]) });
      out.CellOfTet.push_back(static_cast<localremesh::Index>(c));
      if (regions)
      {
        out.Regions.push_back(std::llround(regions->GetComponent(c, 0)));
      }
      continue;
    }
    // Every triangle of another cell (its own faces, or itself when it is a
    // triangle) locks the tet face it touches.
    input->GetCell(c, cell);
    auto addTriangle = [&out](vtkIdList* ids) {
      if (ids->GetNumberOfIds() == 3)
      {
        std::array<localremesh::Index, 3> key = { static_cast<localremesh::Index>(ids->GetId(0)),
          static_cast<localremesh::Index>(ids->GetId(1)), static_cast<localremesh::Index>(ids->GetId(2)) };
        std::sort(key.begin(), key.end());
        out.NonTetFaces.insert(key);
      }
    };
    if (cell->GetCellDimension() == 3)
    {
      for (int f = 0; f < cell->GetNumberOfFaces(); ++f)
      {
        addTriangle(cell->GetFace(f)->GetPointIds());
      }
    }
    else if (cell->GetCellDimension() == 2)
    {
      addTriangle(cell->GetPointIds());
    }
  }
  out.CellOfTet.shrink_to_fit();
  out.Mesh = localremesh::TetMesh(std::move(points), std::move(tets));
  out.StartTracking();
  return !adjacency || BuildAdjacency(out, error);
}

std::string ConformityProblem(vtkUnstructuredGrid* input)
{
  std::vector<localremesh::Tet> tets;
  std::vector<vtkIdType> cellOfTet;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    if (input->GetCellType(c) != VTK_TETRA)
    {
      continue;
    }
    vtkIdType n;
    const vtkIdType* p;
    input->GetCellPoints(c, n, p, ids);
    const localremesh::Tet t = { localremesh::Index(p[0]), localremesh::Index(p[1]), localremesh::Index(p[2]),
      localremesh::Index(p[3]) };
    if (localremesh::RepeatedNode(t) != localremesh::kNoIndex)
    {
      return localremesh::RepeatedNodeProblem("cell " + std::to_string(c), localremesh::RepeatedNode(t));
    }
    tets.push_back(t);
    cellOfTet.push_back(c);
  }
  const localremesh::OverSharedFaces over = localremesh::FindOverSharedFaces(
    tets, localremesh::Index(input->GetNumberOfPoints()), SMPParallelFor());
  if (over.Count == 0)
  {
    return {};
  }
  return std::to_string(over.Count) + " face(s) shared by three or more tets; the first: " +
    localremesh::OverSharedFaceProblem(
      over.First, "cell " + std::to_string(cellOfTet[over.FirstTet]), over.FirstShares);
}

bool BuildAdjacency(TetMeshInput& in, std::string& error)
{
  const std::string problem =
    in.Mesh.BuildAdjacency([&in](localremesh::Index t) { return "cell " + std::to_string(in.CellOfTet[t]); },
      SMPParallelFor());
  error = localremesh::api::NotAMeshProblem(problem);
  return error.empty();
}

std::vector<std::uint64_t> ReadSweepMemory(vtkUnstructuredGrid* input, const TetMeshInput& in)
{
  auto* array = vtkTypeUInt64Array::SafeDownCast(input->GetCellData()->GetAbstractArray(kSweepMemory));
  std::vector<std::uint64_t> memory;
  if (array && array->GetNumberOfComponents() == 1 && array->GetNumberOfTuples() == input->GetNumberOfCells())
  {
    memory.resize(in.CellOfTet.size());
    for (std::size_t t = 0; t < memory.size(); ++t)
    {
      memory[t] = array->GetValue(in.CellOfTet[t]);
    }
  }
  return memory;
}

void WriteSweepMemory(const std::vector<std::uint64_t>& memory, const std::vector<localremesh::Index>& cellSlots,
  vtkUnstructuredGrid* output)
{
  vtkNew<vtkTypeUInt64Array> array;
  array->SetName(kSweepMemory);
  array->SetNumberOfValues(static_cast<vtkIdType>(cellSlots.size()));
  for (std::size_t c = 0; c < cellSlots.size(); ++c)
  {
    const localremesh::Index s = cellSlots[c];
    array->SetValue(static_cast<vtkIdType>(c),
      s != localremesh::kNoIndex && static_cast<std::size_t>(s) < memory.size() ? memory[s] : 0);
  }
  output->GetCellData()->AddArray(array);
}

localremesh::Objective ObjectiveOf(int property)
{
  static_assert(int(localremesh::Objective::EAS) == 0 && localremesh::kNumberOfObjectives == 4,
    "the filters clamp Objective to 0-3");
  return static_cast<localremesh::Objective>(property);
}

localremesh::ParallelForFunction SMPParallelFor()
{
  return [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
    // A short loop is a batch of tries of very unequal cost (a size change
    // with its neighbourhood reconnected can take 40 times another): one per
    // task balances the threads. Long loops keep vtkSMPTools' own grain.
    const vtkIdType grain = n <= kOnePerTask ? 1 : 0;
    vtkSMPTools::For(0, static_cast<vtkIdType>(n), grain, [&body](vtkIdType begin, vtkIdType end) {
      body(begin, end);
    });
  };
}

bool WithEveryCore(const std::function<bool()>& stage)
{
#if VTK_SMP_ENABLE_STDTHREAD
  // (asked each time: a script may choose a backend between runs)
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE") && std::string(vtkSMPTools::GetBackend()) == "Sequential")
  {
    bool ok = false;
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ std::string("STDThread") }, [&] { ok = stage(); });
    return ok;
  }
#endif
  return stage();
}

int SMPParallelWidth()
{
  return std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
}

std::function<bool(double)> ProgressCallback(vtkAlgorithm* algorithm)
{
  return [algorithm, reported = -1.0](double fraction) mutable {
    if (fraction - reported >= 0.01)
    {
      reported = fraction;
      algorithm->UpdateProgress(0.95 * fraction);
    }
    return !algorithm->GetAbortExecute();
  };
}

void WriteCells(vtkUnstructuredGrid* input, const TetMeshInput& in, vtkUnstructuredGrid* output,
  const std::vector<vtkIdType>* pointMap, std::vector<localremesh::Index>* cellSlots)
{
  const localremesh::TetMesh& mesh = in.Mesh;
  std::vector<char> written(mesh.NumberOfSlots(), 0);
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  // exact sizes: no growth by doubling (memory is one of the targets)
  const vtkIdType cells = mesh.NumberOfTets() + input->GetNumberOfCells() - in.CellOfTet.size();
  const vtkIdType otherIds = input->GetCells()->GetNumberOfConnectivityIds() - 4 * in.CellOfTet.size();
  outCD->CopyAllocate(inCD, cells);
  output->AllocateExact(cells, otherIds + 4 * mesh.NumberOfTets());
  if (cellSlots)
  {
    cellSlots->clear();
    cellSlots->reserve(cells);
  }
  // the cell data is copied at the end, all cells at once
  vtkNew<vtkIdList> fromIds, toIds;
  fromIds->Allocate(cells);
  toIds->Allocate(cells);
  std::vector<vtkIdType> mapped;
  auto insert = [&](int type, vtkIdType npts, const vtkIdType* pts, vtkIdType from, localremesh::Index slot) {
    if (pointMap)
    {
      mapped.assign(pts, pts + npts);
      for (vtkIdType& id : mapped)
      {
        id = (*pointMap)[id];
      }
      pts = mapped.data();
    }
    fromIds->InsertNextId(from);
    toIds->InsertNextId(output->InsertNextCell(type, npts, pts));
    if (cellSlots)
    {
      cellSlots->push_back(slot);
    }
  };
  vtkNew<vtkIdList> ids;
  // CellOfTet ascends: the input's tets were made slots in cell order
  std::size_t next = 0;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const bool tet = next < in.CellOfTet.size() && in.CellOfTet[next] == c;
    const localremesh::Index s = tet ? static_cast<localremesh::Index>(next++) : localremesh::kNoIndex;
    if (s == localremesh::kNoIndex)
    {
      input->GetCellPoints(c, ids);
      insert(input->GetCellType(c), ids->GetNumberOfIds(), ids->GetPointer(0), c, s);
      continue;
    }
    vtkIdType npts;
    const vtkIdType* pts;
    input->GetCellPoints(c, npts, pts);
    const localremesh::Tet& nodes = mesh.Nodes(s);
    if (mesh.IsAlive(s) && std::equal(nodes.begin(), nodes.end(), pts))
    {
      insert(VTK_TETRA, 4, pts, c, s);
      written[s] = 1;
    }
  }
  for (localremesh::Index s = 0; s < mesh.NumberOfSlots(); ++s)
  {
    if (mesh.IsAlive(s) && !written[s])
    {
      const localremesh::Tet& nodes = mesh.Nodes(s);
      const vtkIdType pts[4] = { nodes[0], nodes[1], nodes[2], nodes[3] };
      insert(VTK_TETRA, 4, pts, in.CellOfTet[in.Origin[s]], s);
    }
  }
  outCD->CopyData(inCD, fromIds, toIds);
  outCD->Squeeze();
}

void WriteSurfaceBounds(const std::vector<localremesh::BoundedTet>& bounded,
  const std::vector<localremesh::Index>& coreNodes, vtkUnstructuredGrid* output)
{
  vtkNew<vtkIdList> ids;
  auto nodesOf = [&](std::size_t c) {
    localremesh::Tet nodes{ localremesh::kNoIndex, localremesh::kNoIndex, localremesh::kNoIndex, localremesh::kNoIndex };
    if (output->GetCellType(static_cast<vtkIdType>(c)) == VTK_TETRA)
    {
      output->GetCellPoints(static_cast<vtkIdType>(c), ids);
      for (int k = 0; k < 4; ++k)
      {
        nodes[k] = static_cast<localremesh::Index>(ids->GetId(k));
      }
    }
    return nodes;
  };
  const std::vector<double> bounds = localremesh::SurfaceBoundsOfCells(
    bounded, static_cast<std::size_t>(output->GetNumberOfCells()), nodesOf, coreNodes);
  vtkNew<vtkDoubleArray> array;
  array->SetName(localremesh::kSurfaceBoundArray);
  array->SetNumberOfValues(static_cast<vtkIdType>(bounds.size()));
  std::copy(bounds.begin(), bounds.end(), array->GetPointer(0));
  output->GetCellData()->AddArray(array);
}

NodeChanges WriteEditedMesh(vtkUnstructuredGrid* input, const TetMeshInput& in, vtkUnstructuredGrid* output,
  std::vector<localremesh::Index>* coreNodes, const std::vector<std::uint64_t>* memory, bool doublePoints)
{
  const localremesh::TetMesh& mesh = in.Mesh;
  const std::vector<localremesh::PointEvent>& events = in.Events;
  const std::vector<std::uint8_t>& repair = in.Kind;
  const vtkIdType inputPoints = input->GetNumberOfPoints();
  std::vector<char> gone(mesh.NumberOfPoints(), 0), moved(mesh.NumberOfPoints(), 0);
  for (localremesh::Index v : in.Deleted)
  {
    gone[v] = 1;
  }
  for (const localremesh::PointEvent& e : events)
  {
    moved[e.Node] = 1;
  }
  std::vector<vtkIdType> pointMap(mesh.NumberOfPoints(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataType(doublePoints ? VTK_DOUBLE : input->GetPoints()->GetDataType());
  vtkNew<vtkUnsignedCharArray> nodeOrigin;
  nodeOrigin->SetName("NodeOrigin");
  vtkNew<vtkIdTypeArray> originalId;
  originalId->SetName("OriginalPointId");
  std::vector<localremesh::Index> kept;
  NodeChanges changes;
  for (localremesh::Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const bool created = v >= inputPoints;
    if (gone[v] || (created && mesh.IncidentTet(v) == localremesh::kNoIndex))
    {
      continue;
    }
    pointMap[v] = static_cast<vtkIdType>(kept.size());
    kept.push_back(v);
    double p[3];
    if (created || moved[v])
    {
      points->InsertNextPoint(mesh.Point(v).data());
    }
    else
    {
      input->GetPoints()->GetPoint(v, p); // the input's value, bit for bit
      points->InsertNextPoint(p);
    }
    if (!created && moved[v])
    {
      input->GetPoints()->GetPoint(v, p);
      const localremesh::Vec3 q = mesh.Point(v);
      changes.LargestDisplacement = std::max(changes.LargestDisplacement,
        std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])));
    }
    changes.Created += created;
    changes.Moved += !created && moved[v];
    nodeOrigin->InsertNextValue(created ? 1 : moved[v] ? 2 : 0);
    originalId->InsertNextValue(created ? -1 : v);
  }
  changes.Deleted = inputPoints - (static_cast<vtkIdType>(kept.size()) - changes.Created);
  output->SetPoints(points);

  vtkNew<vtkPointData> work;
  ReplayPointData(input->GetPointData(), mesh.NumberOfPoints(), events, work);
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyGlobalIdsOn();
  outPD->CopyAllocate(work, static_cast<vtkIdType>(kept.size()));
  vtkNew<vtkIdList> from, to;
  from->SetNumberOfIds(static_cast<vtkIdType>(kept.size()));
  to->SetNumberOfIds(static_cast<vtkIdType>(kept.size()));
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    from->SetId(static_cast<vtkIdType>(i), kept[i]);
    to->SetId(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i));
  }
  outPD->CopyData(work, from, to);
  if (vtkDataArray* global = outPD->GetGlobalIds())
  {
    // A node's global id is its own: the input's for its nodes (moved ones
    // too, whose other data is interpolated), new ones after the largest.
    vtkDataArray* inputIds = input->GetPointData()->GetGlobalIds();
    double next = inputIds->GetNumberOfTuples() ? inputIds->GetRange(0)[1] + 1 : 0;
    for (std::size_t i = 0; i < kept.size(); ++i)
    {
      const bool created = static_cast<vtkIdType>(kept[i]) >= inputPoints;
      global->SetTuple1(static_cast<vtkIdType>(i), created ? next++ : inputIds->GetTuple1(kept[i]));
    }
  }
  outPD->AddArray(nodeOrigin);
  outPD->AddArray(originalId);
  vtkLocalRemeshFieldData::CarryUpstream(input->GetFieldData(), output->GetFieldData());

  std::vector<localremesh::Index> cellSlots;
  WriteCells(input, in, output, &pointMap, &cellSlots);
  vtkNew<vtkUnsignedCharArray> repairType;
  repairType->SetName("RepairType");
  repairType->SetNumberOfValues(static_cast<vtkIdType>(cellSlots.size()));
  for (std::size_t c = 0; c < cellSlots.size(); ++c)
  {
    const localremesh::Index s = cellSlots[c];
    repairType->SetValue(static_cast<vtkIdType>(c),
      s != localremesh::kNoIndex && s < static_cast<localremesh::Index>(repair.size()) ? repair[s] : 0);
  }
  output->GetCellData()->AddArray(repairType);
  if (memory)
  {
    WriteSweepMemory(*memory, cellSlots, output);
  }
  if (coreNodes)
  {
    *coreNodes = std::move(kept);
  }
  return changes;
}

void WriteUnchangedMesh(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output)
{
  output->ShallowCopy(input);
  const vtkIdType points = input->GetNumberOfPoints();
  vtkNew<vtkUnsignedCharArray> nodeOrigin;
  nodeOrigin->SetName("NodeOrigin");
  nodeOrigin->SetNumberOfValues(points);
  nodeOrigin->Fill(0);
  vtkNew<vtkIdTypeArray> originalId;
  originalId->SetName("OriginalPointId");
  originalId->SetNumberOfValues(points);
  std::iota(originalId->Begin(), originalId->End(), vtkIdType(0));
  vtkNew<vtkUnsignedCharArray> repairType;
  repairType->SetName("RepairType");
  repairType->SetNumberOfValues(input->GetNumberOfCells());
  repairType->Fill(0);
  output->GetPointData()->AddArray(nodeOrigin);
  output->GetPointData()->AddArray(originalId);
  output->GetCellData()->AddArray(repairType);
}

bool IsDisplacementArray(vtkDataArray* array, int association, std::string& error)
{
  const std::string name = array->GetName() ? array->GetName() : "";
  error = association != vtkDataObject::FIELD_ASSOCIATION_POINTS
    ? localremesh::api::DisplacementNotPointsProblem(name)
    : localremesh::api::DisplacementComponentsProblem(name, array->GetNumberOfComponents());
  return error.empty();
}

/// Marks the nodes of any cell in `used`, and those of non-tet and ghost cells
/// (which pass through unchanged) in `prescribed`.
static void MarkCellNodes(vtkUnstructuredGrid* input, std::vector<char>& prescribed, std::vector<char>& used)
{
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const bool other = input->GetCellType(c) != VTK_TETRA || IsGhostCell(ghosts, c);
    vtkIdType npts;
    const vtkIdType* pts;
    input->GetCellPoints(c, npts, pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      used[pts[k]] = 1;
      prescribed[pts[k]] = prescribed[pts[k]] || other;
    }
  }
}

/// The array's displacements; false with `error` when a prescribed node of a
/// cell has a non-finite one (the free nodes' values are only a start).
static bool ReadDisplacements(vtkDataArray* array, const std::vector<char>& prescribed, const std::vector<char>& used,
  std::vector<localremesh::Vec3>& displacement, std::string& error)
{
  for (std::size_t v = 0; v < displacement.size(); ++v)
  {
    array->GetTuple(vtkIdType(v), displacement[v].data());
  }
  error = localremesh::api::CheckDisplacements(array->GetName(), prescribed, used, displacement);
  return error.empty();
}

bool ReadPrescribedMotion(vtkUnstructuredGrid* input, const TetMeshInput& in, vtkDataArray* array,
  std::vector<char>& prescribed, std::vector<localremesh::Vec3>& displacement, std::string& error)
{
  const localremesh::TetMesh& mesh = in.Mesh;
  prescribed = localremesh::PrescribedNodes(mesh, localremesh::ComputeLocks(mesh, in.Regions, in.NonTetFaces));
  std::vector<char> used(mesh.NumberOfPoints(), 0);
  MarkCellNodes(input, prescribed, used);
  displacement.assign(mesh.NumberOfPoints(), localremesh::Vec3{ 0, 0, 0 });
  return ReadDisplacements(array, prescribed, used, displacement, error);
}
}
