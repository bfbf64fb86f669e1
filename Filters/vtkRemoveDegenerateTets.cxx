#include "vtkRemoveDegenerateTets.h"

#include "vtkLocalRemeshConversion.h"
#include "vtkLocalRemeshFieldData.h"
#include "vtkLocalRemeshOptions.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkUnstructuredGrid.h"

#include "Base/ThreadScratch.h"
#include "Repair/DegenerateRemoval.h"
#include "Repair/RepairComparison.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

vtkStandardNewMacro(vtkRemoveDegenerateTets);

vtkRemoveDegenerateTets::vtkRemoveDegenerateTets()
{
  vtkLocalRemeshOptions::SetRemovalProperties(this, localremesh::DegenerateRemovalOptions());
}

namespace
{
// The Table 2 experiment: what each repair would give each tet below the EAS
// threshold, as cell arrays on an unchanged copy of the input.
void WriteComparison(vtkUnstructuredGrid* input, const vtkLocalRemeshConversion::TetMeshInput& in,
  const localremesh::DegenerateRemovalOptions& options, vtkUnstructuredGrid* output)
{
  output->ShallowCopy(input);
  // before (index 0), then after each type's repair (its DegenerateType)
  vtkNew<vtkDoubleArray> arrays[localremesh::TypeIV + 1];
  for (int k = 0; k <= localremesh::TypeIV; ++k)
  {
    arrays[k]->SetName(("RepairQuality" + (k ? localremesh::DegenerateTypeKey(k) : "Before")).c_str());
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
    const localremesh::RepairComparison c =
      localremesh::CompareRepairs(in, { t, q }, locked, options.Quality, options.TypeIBreakPoint);
    arrays[0]->SetValue(in.CellOfTet[t], c.Before);
    for (int k = localremesh::TypeI; k <= localremesh::TypeIV; ++k)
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

bool vtkRemoveDegenerateTets::RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool)
{
  const auto start = std::chrono::steady_clock::now();
  vtkLocalRemeshConversion::TetMeshInput in;
  std::string error;
  if (!vtkLocalRemeshConversion::ToTetMesh(input, this->RegionArray.c_str(), in, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }

  localremesh::DegenerateRemovalOptions options = vtkLocalRemeshOptions::Removal(this);
  // the reconnection passes keep the sweep's memory (SweepMemory.h) up to
  // date around the repairs, for the Reconnect that follows
  std::vector<std::uint64_t> memory = vtkLocalRemeshConversion::ReadSweepMemory(input, in);
  localremesh::StageContext context = vtkLocalRemeshOptions::Context(this);
  context.SweepMemory = &memory;
  if (this->CompareRepairs)
  {
    WriteComparison(input, in, options, output);
    return true;
  }
  localremesh::DegenerateRemovalReport report;
  vtkLocalRemeshConversion::NodeChanges nodes;
  std::vector<localremesh::Index> coreNodes;
  if (localremesh::HasTetsToRepair(in.Mesh, options, context, report))
  {
    report = localremesh::RemoveDegenerateTets(in, options, context);
    nodes = vtkLocalRemeshConversion::WriteEditedMesh(
      input, in, output, &coreNodes, &memory);
  }
  else
  {
    // nothing to repair (a loop's steady state): no locks, no rebuilt output
    vtkLocalRemeshConversion::WriteUnchangedMesh(input, output);
  }
  vtkLocalRemeshConversion::WriteSurfaceBounds(report.BoundedLeft, coreNodes, output);

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkLocalRemeshFieldData::AddSummary(output->GetFieldData(), localremesh::api::RemovalRecords(report, nodes, seconds));

  if (report.Aborted)
  {
    vtkWarningMacro("Removal aborted; the output has the repairs made until then.");
  }
  return true;
}

void vtkRemoveDegenerateTets::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkLocalRemeshProperties::PrintThresholds(os, indent, this);
  os << indent << "Objective: " << this->Objective << "\n";
  vtkLocalRemeshProperties::PrintRemoval(os, indent, this);
  os << indent << "CompareRepairs: " << this->CompareRepairs << "\n";
}
