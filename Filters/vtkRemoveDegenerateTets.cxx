#include "vtkRemoveDegenerateTets.h"

#include "vtkLocalRemeshConversion.h"
#include "vtkLocalRemeshFieldData.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "DegenerateRemoval.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

vtkStandardNewMacro(vtkRemoveDegenerateTets);

using vtkLocalRemeshFieldData::AddCounts;
using vtkLocalRemeshFieldData::AddTuple;

namespace
{
// Per type I-IV (entries 1-4 of a report array).
std::vector<std::int64_t> ByType(const std::array<std::int64_t, 5>& counts)
{
  return { counts[1], counts[2], counts[3], counts[4] };
}

// Point data of every core node, input nodes first: the repairs' events
// replayed in order, each node interpolated from its sources as they were then.
void ReplayPointData(vtkPointData* input, vtkIdType nodes,
  const std::vector<localremesh::PointEvent>& events, vtkPointData* work)
{
  work->CopyAllocate(input, nodes);
  for (vtkIdType i = 0; i < input->GetNumberOfTuples(); ++i)
  {
    work->CopyData(input, i, i);
  }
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

// The Table 2 experiment: what each repair would give each tet below the EAS
// threshold, as cell arrays on an unchanged copy of the input.
void WriteComparison(vtkUnstructuredGrid* input, const vtkLocalRemeshConversion::TetMeshInput& in,
  const localremesh::DegenerateRemovalOptions& options, vtkUnstructuredGrid* output)
{
  output->ShallowCopy(input);
  const char* names[5] = { "RepairQualityBefore", "RepairQualityTypeI", "RepairQualityTypeII",
    "RepairQualityTypeIII", "RepairQualityTypeIV" };
  vtkNew<vtkDoubleArray> arrays[5];
  for (int k = 0; k < 5; ++k)
  {
    arrays[k]->SetName(names[k]);
    arrays[k]->SetNumberOfValues(input->GetNumberOfCells());
    arrays[k]->Fill(std::numeric_limits<double>::quiet_NaN());
  }
  const localremesh::TetMesh& mesh = in.Mesh;
  const localremesh::LockedFaceSet locked(mesh, localremesh::ComputeLocks(mesh, in.Regions, in.NonTetFaces));
  for (localremesh::Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    localremesh::Vec3 p[4];
    mesh.GetTetPoints(t, p);
    const localremesh::TetQuality q = localremesh::ComputeTetQuality(p);
    if (q.EAS >= options.Thresholds.EAS)
    {
      continue;
    }
    const localremesh::RepairComparison c = localremesh::CompareRepairs(
      mesh, t, q, locked, in.Regions, options.Quality, options.TypeIBreakPoint);
    arrays[0]->SetValue(in.CellOfTet[t], c.Before);
    for (int k = 1; k < 5; ++k)
    {
      arrays[k]->SetValue(in.CellOfTet[t], c.After[k]);
    }
  }
  for (auto& array : arrays)
  {
    output->GetCellData()->AddArray(array);
  }
}
}

int vtkRemoveDegenerateTets::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  const auto start = std::chrono::steady_clock::now();
  if (input->GetNumberOfCells() == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  vtkLocalRemeshConversion::TetMeshInput in;
  std::string error;
  if (!vtkLocalRemeshConversion::ToTetMesh(input, this->RegionArray.c_str(), in, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const vtkIdType inputPoints = input->GetNumberOfPoints();
  std::vector<localremesh::Index> origin(in.Mesh.NumberOfSlots());
  std::iota(origin.begin(), origin.end(), 0);
  std::vector<std::uint8_t> repair;

  localremesh::DegenerateRemovalOptions options;
  options.Thresholds = { this->SEThreshold, this->NEThreshold, this->EASThreshold, this->EEThreshold };
  options.Quality = static_cast<localremesh::Objective>(this->Objective);
  options.TypeIBreakPoint = static_cast<localremesh::BreakPoint>(this->TypeIBreakPoint);
  options.TryAllRepairs = this->TryAllRepairs;
  options.MaxPasses = this->MaxPasses;
  options.ReconnectBetweenPasses = this->ReconnectBetweenPasses;
  options.ReconnectEachRepair = this->ReconnectEachRepair;
  options.Reconnection.ParallelFor = vtkLocalRemeshConversion::SMPParallelFor();
  options.Progress = vtkLocalRemeshConversion::ProgressCallback(this);
  if (this->CompareRepairs)
  {
    WriteComparison(input, in, options, output);
    return 1;
  }
  const localremesh::DegenerateRemovalReport report = localremesh::RemoveDegenerateTets(
    in.Mesh, in.Regions, in.NonTetFaces, origin, repair, options);

  // Output points: the input's that no repair deleted (same order, bit for
  // bit unless moved), then the new nodes still in use.
  const localremesh::TetMesh& mesh = in.Mesh;
  std::vector<char> deleted(mesh.NumberOfPoints(), 0);
  for (localremesh::Index v : report.DeletedNodes)
  {
    deleted[v] = 1;
  }
  std::vector<char> moved(mesh.NumberOfPoints(), 0);
  for (const localremesh::PointEvent& e : report.Events)
  {
    moved[e.Node] = 1;
  }
  std::vector<vtkIdType> pointMap(mesh.NumberOfPoints(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  vtkNew<vtkUnsignedCharArray> nodeOrigin;
  nodeOrigin->SetName("NodeOrigin");
  vtkNew<vtkIdTypeArray> originalId;
  originalId->SetName("OriginalPointId");
  std::vector<vtkIdType> coreNode;
  double largestMove = 0.0;
  vtkIdType movedCount = 0, createdCount = 0;
  for (localremesh::Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const bool created = v >= inputPoints;
    if (deleted[v] || (created && mesh.IncidentTet(v) == localremesh::kNoIndex))
    {
      continue;
    }
    pointMap[v] = static_cast<vtkIdType>(coreNode.size());
    coreNode.push_back(v);
    if (created || moved[v])
    {
      points->InsertNextPoint(mesh.Point(v).data());
    }
    else
    {
      double p[3];
      input->GetPoints()->GetPoint(v, p); // the input's value, bit for bit
      points->InsertNextPoint(p);
    }
    if (!created && moved[v])
    {
      double p[3];
      input->GetPoints()->GetPoint(v, p);
      const localremesh::Vec3 q = mesh.Point(v);
      largestMove = std::max(largestMove,
        std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])));
    }
    createdCount += created;
    movedCount += !created && moved[v];
    nodeOrigin->InsertNextValue(created ? 1 : moved[v] ? 2 : 0);
    originalId->InsertNextValue(created ? -1 : v);
  }
  const vtkIdType deletedCount = inputPoints - (static_cast<vtkIdType>(coreNode.size()) - createdCount);
  output->SetPoints(points);

  vtkNew<vtkPointData> work;
  ReplayPointData(input->GetPointData(), mesh.NumberOfPoints(), report.Events, work);
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(work, static_cast<vtkIdType>(coreNode.size()));
  for (std::size_t i = 0; i < coreNode.size(); ++i)
  {
    outPD->CopyData(work, coreNode[i], static_cast<vtkIdType>(i));
  }
  outPD->AddArray(nodeOrigin);
  outPD->AddArray(originalId);
  output->GetFieldData()->ShallowCopy(input->GetFieldData());

  std::vector<localremesh::Index> cellSlots;
  vtkLocalRemeshConversion::WriteCells(input, in, origin, output, &pointMap, &cellSlots);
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

  vtkFieldData* fd = output->GetFieldData();
  AddCounts(fd, "DegenerateFound", ByType(report.Found));
  AddCounts(fd, "DegenerateRepaired", ByType(report.Repaired));
  AddCounts(fd, "DegenerateLeft", ByType(report.Left));
  const char* reasons[6] = { "LeftNotTried", "LeftNoRepairApplies", "LeftLocked", "LeftNotConforming",
    "LeftWouldInvert", "LeftWouldLowerQuality" };
  for (int why = 0; why < 6; ++why)
  {
    std::array<std::int64_t, 5> counts{};
    for (int type = 1; type <= 4; ++type)
    {
      counts[type] = report.LeftBecause[type][why];
    }
    AddCounts(fd, reasons[why], ByType(counts));
  }
  const auto& made = report.RepairsMade; // Type I-IV's repairs, then moves, then insertions
  AddCounts(fd, "RepairsByMethod", { made[1], made[2], made[3], made[4], made[5], made[6] });
  AddTuple(fd, "NodeChanges", { "Moved", "Created", "Deleted" },
    { double(movedCount), double(createdCount), double(deletedCount) });
  AddTuple(fd, "LargestNodeDisplacement", { "Distance" }, { largestMove });
  AddTuple(fd, "ObjectiveMinimum", { "Before", "After" }, { report.MinBefore, report.MinAfter });
  AddTuple(fd, "RemovalPasses", { "Passes", "Reconnections" }, { double(report.Passes), double(report.Reconnections) });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  AddTuple(fd, "RemoveSeconds", { "Seconds" }, { seconds });

  const std::int64_t left = report.Left[1] + report.Left[2] + report.Left[3] + report.Left[4];
  if (left > 0)
  {
    std::ostringstream text;
    text << left << " degenerate tet(s) left (Type I-IV: " << report.Left[1] << ", " << report.Left[2]
         << ", " << report.Left[3] << ", " << report.Left[4]
         << "); why the last repair failed for each type is in the field data arrays Left*";
    vtkWarningMacro(<< text.str());
  }
  if (report.Aborted)
  {
    vtkWarningMacro("Removal aborted; the output has the repairs made until then.");
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRemoveDegenerateTets::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Thresholds SE/NE/EAS/EE: " << this->SEThreshold << " " << this->NEThreshold << " "
     << this->EASThreshold << " " << this->EEThreshold << "\n";
  os << indent << "Objective: " << this->Objective << "\n";
  os << indent << "TypeIBreakPoint: " << this->TypeIBreakPoint << "\n";
  os << indent << "TryAllRepairs: " << this->TryAllRepairs << "\n";
  os << indent << "MaxPasses: " << this->MaxPasses << "\n";
  os << indent << "ReconnectBetweenPasses: " << this->ReconnectBetweenPasses << "\n";
  os << indent << "ReconnectEachRepair: " << this->ReconnectEachRepair << "\n";
  os << indent << "CompareRepairs: " << this->CompareRepairs << "\n";
  os << indent << "RegionArray: " << this->RegionArray << "\n";
}
