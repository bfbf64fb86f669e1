#include "vtkReconnectDPFlips.h"

#include "vtkLocalRemeshConversion.h"
#include "vtkLocalRemeshFieldData.h"
#include "vtkLocalRemeshOptions.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include "Base/ThreadScratch.h"
#include "Reconnect/Reconnection.h"
#include "Reconnect/SweepMemory.h"

#include <chrono>
#include <numeric>

vtkStandardNewMacro(vtkReconnectDPFlips);

namespace
{
/// RecordChanges' arrays: one value per change made, in order.
struct ChangeRecord
{
  vtkNew<vtkIntArray> Operation, Size;
  vtkNew<vtkDoubleArray> Before, After;

  void Add(const localremesh::ReconnectionChange& change)
  {
    this->Operation->InsertNextValue(change.EdgeRemoval ? 0 : 1);
    this->Size->InsertNextValue(change.Size);
    this->Before->InsertNextValue(change.QualityBefore);
    this->After->InsertNextValue(change.QualityAfter);
  }
  void AddTo(vtkFieldData* fd)
  {
    this->Operation->SetName("ChangeOperation");
    this->Size->SetName("ChangeSize");
    this->Before->SetName("ChangeQualityBefore");
    this->After->SetName("ChangeQualityAfter");
    fd->AddArray(this->Operation);
    fd->AddArray(this->Size);
    fd->AddArray(this->Before);
    fd->AddArray(this->After);
  }
};

}

vtkReconnectDPFlips::vtkReconnectDPFlips()
{
  vtkLocalRemeshOptions::SetReconnectionProperties(this, localremesh::ReconnectionOptions());
}

bool vtkReconnectDPFlips::RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool)
{
  const auto start = std::chrono::steady_clock::now();
  vtkLocalRemeshConversion::TetMeshInput in;
  std::string error;
  if (!vtkLocalRemeshConversion::ToTetMesh(input, this->RegionArray.c_str(), in, error, false))
  {
    vtkErrorMacro(<< error);
    return false;
  }

  // Candidate changes are searched for in parallel with the SMP backend the
  // user chose; the result is the same for any backend.
  localremesh::ReconnectionOptions options = vtkLocalRemeshOptions::Reconnection(this);
  ChangeRecord changes;
  if (this->RecordChanges)
  {
    options.ChangeMade = [&changes](const localremesh::ReconnectionChange& change) { changes.Add(change); };
  }
  std::vector<std::uint64_t> memory = vtkLocalRemeshConversion::ReadSweepMemory(input, in);
  localremesh::StageContext context = vtkLocalRemeshOptions::Context(this);
  context.SweepMemory = &memory;
  localremesh::ReconnectionReport report;
  if (localremesh::NothingToGain(in, options, context, report))
  {
    // every tet that could gain was looked at by an earlier run, and nothing
    // near it changed since: the input is the output (no adjacency built)
    output->ShallowCopy(input);
  }
  else
  {
    if (!vtkLocalRemeshConversion::BuildAdjacency(in, error))
    {
      vtkErrorMacro(<< error);
      return false;
    }
    // (the boundary, the faces at non-tet cells and those between regions stay:
    // the sweep reads them from the adjacency and the regions)
    report = localremesh::Reconnect(in, options, context);
    in.Mesh.KeepTetsOnly(); // less memory while the output is written

    // Same points, same point data: not one node moves.
    output->SetPoints(input->GetPoints());
    output->GetPointData()->ShallowCopy(input->GetPointData());
    vtkLocalRemeshFieldData::CarryUpstream(input->GetFieldData(), output->GetFieldData());
    std::vector<localremesh::Index> cellSlots;
    vtkLocalRemeshConversion::WriteCells(input, in, output, nullptr, &cellSlots);
    vtkLocalRemeshConversion::WriteSweepMemory(memory, cellSlots, output);
  }

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkLocalRemeshFieldData::AddSummary(
    output->GetFieldData(), localremesh::api::ReconnectionRecords(report, options.ThresholdSweep, seconds));
  if (this->RecordChanges)
  {
    changes.AddTo(output->GetFieldData());
  }
  if (report.Aborted)
  {
    vtkWarningMacro("Reconnection aborted; the output has the changes made until then.");
  }
  return true;
}

void vtkReconnectDPFlips::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Objective: " << this->Objective << "\n";
  vtkLocalRemeshProperties::PrintReconnection(os, indent, this);
  os << indent << "RecordChanges: " << this->RecordChanges << "\n";
}
