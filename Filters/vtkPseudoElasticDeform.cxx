#include "vtkPseudoElasticDeform.h"

#include "vtkLocalRemeshConversion.h"
#include "vtkLocalRemeshOptions.h"

#include "Api/InputProblems.h"
#include "vtkLocalRemeshFieldData.h"
#include "vtkLocalRemeshSeams.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include "Motion/MeshMotion.h"

#include <chrono>
#include <sstream>

vtkStandardNewMacro(vtkPseudoElasticDeform);

using vtkLocalRemeshFieldData::AddTuple;

vtkPseudoElasticDeform::vtkPseudoElasticDeform()
{
  const localremesh::MeshMotionOptions o;
  this->Solver = int(o.Solve.Solver);
  this->Tolerance = o.Solve.Tolerance;
  this->MaxIterations = o.Solve.MaxIterations;
  this->WarmStart = o.Solve.WarmStart;
  this->StiffeningExponent = o.Solve.StiffeningExponent;
  this->RigidLayers = o.RigidLayers;
  this->RelaxBelow = o.Relaxation.Below;
  this->MotionReach = o.Reach;
  this->Preconditioner = int(o.Solve.Preconditioner);
  // no default array: the user must say which one holds the displacement
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, static_cast<const char*>(nullptr));
}

int vtkPseudoElasticDeform::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // under MPI one solve over the whole mesh (vtkLocalRemeshSeams.h)
  vtkLocalRemeshSeams::RunOnWhole(vtkMultiProcessController::GetGlobalController(),
    vtkUnstructuredGrid::GetData(inputVector[0]), vtkUnstructuredGrid::GetData(outputVector),
    [this](vtkUnstructuredGrid* in, vtkUnstructuredGrid* out, bool) { return this->RunPiece(in, out); });
  this->UpdateProgress(1.0);
  return 1; // (errors pass the input through, so that a solver's loop goes on)
}

namespace
{
using namespace localremesh;

/// The moved nodes (double precision) and the point array MeshDisplacement.
void WriteMovedPoints(const TetMesh& mesh, const std::vector<Vec3>& displacement, vtkUnstructuredGrid* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.NumberOfPoints());
  vtkNew<vtkDoubleArray> moved;
  moved->SetName("MeshDisplacement");
  moved->SetNumberOfComponents(3);
  moved->SetNumberOfTuples(mesh.NumberOfPoints());
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    points->SetPoint(v, MovedPoint(mesh, displacement, v).data());
    moved->SetTypedTuple(v, displacement[v].data());
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(moved);
}

}

vtkDataArray* vtkPseudoElasticDeform::DisplacementArray(vtkUnstructuredGrid* input, std::string& error)
{
  int association = -1;
  vtkDataArray* array = this->GetInputArrayToProcess(0, input, association);
  vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
  const char* name = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME())
    ? arrayInfo->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  if (!array)
  {
    error = localremesh::api::NoDisplacementArrayProblem(name ? name : "");
    return nullptr;
  }
  return vtkLocalRemeshConversion::IsDisplacementArray(array, association, error) ? array
                                                                                                      : nullptr;
}

bool vtkPseudoElasticDeform::RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output)
{
  const auto start = std::chrono::steady_clock::now();
  output->ShallowCopy(input); // also what bad input gets: the input, unchanged
  if (input->GetNumberOfCells() == 0)
  {
    return true;
  }
  // Errors leave the input as the output, so a pipeline (or a solver's time
  // loop) continues with an unmoved mesh and the message says why.
  auto fail = [this, input, output](const std::string& what) {
    vtkErrorMacro(<< what << "; the input is passed through unchanged");
    output->ShallowCopy(input);
    return true;
  };
  std::string error;
  vtkDataArray* array = this->DisplacementArray(input, error);
  vtkLocalRemeshConversion::TetMeshInput in;
  if (!array || !vtkLocalRemeshConversion::ToTetMesh(input, this->RegionArray.c_str(), in, error))
  {
    return fail(error);
  }
  const TetMesh& mesh = in.Mesh;
  std::vector<char> prescribed;
  std::vector<Vec3> displacement;
  if (!vtkLocalRemeshConversion::ReadPrescribedMotion(input, in, array, prescribed, displacement, error))
  {
    return fail(error);
  }

  MeshMotionOptions options;
  options.RigidLayers = this->RigidLayers;
  options.Relaxation.Below = this->RelaxBelow;
  options.Reach = this->MotionReach;
  PseudoElasticOptions& solve = options.Solve;
  solve.Solver = static_cast<ElasticSolver>(this->Solver);
  solve.Tolerance = this->Tolerance;
  solve.MaxIterations = this->MaxIterations;
  solve.WarmStart = this->WarmStart;
  solve.StiffeningExponent = this->StiffeningExponent;
  solve.Preconditioner = static_cast<CGPreconditioner>(this->Preconditioner);
  const MeshMotionReport report = MoveMesh(mesh, prescribed, displacement, options, vtkLocalRemeshOptions::Context(this));
  if (report.Solve.Aborted)
  {
    vtkWarningMacro("Pseudo-Elastic Deform aborted; the input is passed through unchanged");
    output->ShallowCopy(input);
    return true;
  }
  if (!report.Solve.Converged)
  {
    return fail("The pseudo-elastic solve failed: " + report.Solve.Error);
  }

  WriteMovedPoints(mesh, displacement, output);
  vtkLocalRemeshFieldData::CarryUpstream(input->GetFieldData(), output->GetFieldData());
  vtkLocalRemeshFieldData::AddMotion(output->GetFieldData(), report,
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  AddTuple(output->GetFieldData(), "InvertedTets", { "Before", "After" },
    { double(report.InvertedBefore), double(report.InvertedAfter) });
  if (report.Solve.FlatTets > 0)
  {
    vtkWarningMacro(<< report.Solve.FlatTets << " flat (zero-volume) tets have no stiffness: the motion ignores them");
  }
  if (report.InvertedAfter > 0)
  {
    vtkWarningMacro(<< report.InvertedAfter << " inverted tets after the motion (" << report.InvertedBefore
                    << " before); Local Remesh untangles what flips can");
  }
  return true;
}

void vtkPseudoElasticDeform::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Solver: " << this->Solver << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "Preconditioner: " << this->Preconditioner << "\n";
  os << indent << "WarmStart: " << this->WarmStart << "\n";
  os << indent << "StiffeningExponent: " << this->StiffeningExponent << "\n";
  vtkLocalRemeshProperties::PrintMotion(os, indent, this);
  os << indent << "RegionArray: " << this->RegionArray << "\n";
}
