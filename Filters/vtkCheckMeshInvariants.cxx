#include "vtkCheckMeshInvariants.h"

#include "vtkLocalRemeshConversion.h"
#include "vtkLocalRemeshFieldData.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include "Mesh/MeshInvariants.h"

#include <sstream>

vtkStandardNewMacro(vtkCheckMeshInvariants);

vtkCheckMeshInvariants::vtkCheckMeshInvariants()
  : VolumeTolerance(localremesh::kDefaultVolumeTolerance)
{
  this->SetNumberOfInputPorts(2);
}

namespace
{
// Arrays of `from` (point or cell data) that `to` lacks.
void MissingArrays(vtkFieldData* from, vtkFieldData* to, const char* where, std::vector<std::string>& out)
{
  for (int i = 0; i < from->GetNumberOfArrays(); ++i)
  {
    const char* name = from->GetAbstractArray(i)->GetName();
    if (name && !to->GetAbstractArray(name))
    {
      out.push_back(std::string(where) + " array '" + name + "' is missing");
    }
  }
}

/// The output's point array of input ids (empty: none), as core node ids.
std::vector<localremesh::Index> OriginalIds(vtkUnstructuredGrid* after, const std::string& name)
{
  std::vector<localremesh::Index> original;
  vtkDataArray* ids = name.empty() ? nullptr : after->GetPointData()->GetArray(name.c_str());
  if (ids)
  {
    original.resize(after->GetNumberOfPoints());
    for (vtkIdType i = 0; i < after->GetNumberOfPoints(); ++i)
    {
      original[i] = static_cast<localremesh::Index>(ids->GetComponent(i, 0));
    }
  }
  return original;
}

/// The verdict, the violations and the counts as field data.
void RecordChecks(
  vtkFieldData* fd, const std::vector<std::string>& violations, const localremesh::InvariantReport& report)
{
  vtkNew<vtkIntArray> passed;
  passed->SetName("InvariantsPassed");
  passed->InsertNextValue(violations.empty() ? 1 : 0);
  fd->AddArray(passed);
  vtkNew<vtkStringArray> text;
  text->SetName("InvariantViolations");
  for (const auto& v : violations)
  {
    text->InsertNextValue(v);
  }
  fd->AddArray(text);
  vtkLocalRemeshFieldData::AddTuple(fd, "NodeChanges", { "Kept", "Moved", "Created", "Deleted" },
    { double(report.PointsKept), double(report.PointsMoved), double(report.PointsCreated),
      double(report.PointsDeleted) });
  vtkLocalRemeshFieldData::AddTuple(fd, "Volume", { "Before", "After" }, { report.VolumeBefore, report.VolumeAfter });
  vtkLocalRemeshFieldData::AddTuple(fd, "InvertedTets", { "Before", "After" },
    { double(report.InvertedBefore), double(report.InvertedAfter) });
}
}

int vtkCheckMeshInvariants::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* before = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* after = vtkUnstructuredGrid::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  if (!before || !after)
  {
    vtkErrorMacro("Check Mesh Invariants needs the stage's input and its output.");
    return 0;
  }
  output->ShallowCopy(after);

  const char* region = this->RegionArray.c_str();
  vtkLocalRemeshConversion::TetMeshInput in, out;
  std::string error;
  std::vector<std::string> violations;
  if (!vtkLocalRemeshConversion::ToTetMesh(before, region, in, error))
  {
    vtkErrorMacro("The original mesh cannot be checked: " << error);
    return 0;
  }
  localremesh::InvariantReport report;
  if (!vtkLocalRemeshConversion::ToTetMesh(after, region, out, error))
  {
    violations.push_back("result: " + error);
  }
  else
  {
    const std::vector<localremesh::Index> original = OriginalIds(after, this->OriginalPointIdArray);
    report = localremesh::CheckInvariants({ &in.Mesh, in.Regions, in.NonTetFaces },
      { &out.Mesh, out.Regions, out.NonTetFaces }, original,
      { this->AllowMovedNodes != 0, this->VolumeTolerance, this->PlanarPatchesMayChange != 0 });
    violations.insert(violations.end(), report.Violations.begin(), report.Violations.end());
  }
  MissingArrays(before->GetPointData(), after->GetPointData(), "point", violations);
  MissingArrays(before->GetCellData(), after->GetCellData(), "cell", violations);

  RecordChecks(output->GetFieldData(), violations, report);
  if (!violations.empty())
  {
    std::ostringstream message;
    message << violations.size() << " invariant(s) violated:";
    for (const auto& v : violations)
    {
      message << "\n  " << v;
    }
    vtkWarningMacro(<< message.str());
  }
  return 1;
}

void vtkCheckMeshInvariants::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RegionArray: " << this->RegionArray << "\n";
  os << indent << "OriginalPointIdArray: " << this->OriginalPointIdArray << "\n";
  os << indent << "AllowMovedNodes: " << this->AllowMovedNodes << "\n";
  os << indent << "VolumeTolerance: " << this->VolumeTolerance << "\n";
}
