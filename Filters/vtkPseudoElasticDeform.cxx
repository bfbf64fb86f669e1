#include "vtkPseudoElasticDeform.h"

#include "vtkLocalRemeshConversion.h"
#include "vtkLocalRemeshFieldData.h"
#include "vtkLocalRemeshSeams.h"

#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "Motion/MeshMotion.h"

#include <chrono>
#include <cmath>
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

/// Marks the nodes of any cell in `used`, and those of non-tet and ghost cells
/// (which pass through unchanged) in `prescribed`.
void MarkCellNodes(vtkUnstructuredGrid* input, std::vector<char>& prescribed, std::vector<char>& used)
{
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const bool other = input->GetCellType(c) != VTK_TETRA || vtkLocalRemeshConversion::IsGhostCell(ghosts, c);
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
bool ReadDisplacements(vtkDataArray* array, const std::vector<char>& prescribed, const std::vector<char>& used,
  std::vector<Vec3>& displacement, std::string& error)
{
  vtkIdType bad = 0, firstBad = -1;
  for (std::size_t v = 0; v < displacement.size(); ++v)
  {
    Vec3& d = displacement[v];
    array->GetTuple(vtkIdType(v), d.data());
    const bool finite = std::isfinite(d[0]) && std::isfinite(d[1]) && std::isfinite(d[2]);
    if (prescribed[v] && !finite)
    {
      if (!used[v])
      {
        d = { 0, 0, 0 }; // a point of no cell: nothing to move
      }
      else if (bad++ == 0)
      {
        firstBad = vtkIdType(v);
      }
    }
  }
  if (bad)
  {
    error = std::to_string(bad) + " prescribed node(s) have NaN or infinite values in DisplacementArray '" +
      array->GetName() + "' (the first is point " + std::to_string(firstBad) + ")";
  }
  return bad == 0;
}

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

void RecordMotion(vtkFieldData* fd, const MeshMotionReport& report, double seconds)
{
  AddTuple(fd, "DeformIterations", { "Iterations" }, { double(report.Solve.Iterations) });
  AddTuple(fd, "DeformResidual", { "RelativeResidual" }, { report.Solve.Residual });
  AddTuple(fd, "DeformSolver", { "Solver" }, { double(static_cast<int>(report.Solve.Used)) });
  AddTuple(fd, "RigidNodes", { "Nodes" }, { double(report.Layers.LayerNodes) });
  AddTuple(fd, "InvertedTets", { "Before", "After" }, { double(report.InvertedBefore), double(report.InvertedAfter) });
  AddTuple(fd, "DeformSeconds", { "Seconds" }, { seconds });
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
  const std::string arrayName = array && array->GetName() ? array->GetName() : "";
  if (!array)
  {
    error = name && *name
      ? std::string("The input has no point array '") + name + "' (DisplacementArray)"
      : std::string("No DisplacementArray chosen: pick the point array of prescribed displacements");
  }
  else if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    error = "DisplacementArray '" + arrayName + "' is not a point array";
  }
  else if (array->GetNumberOfComponents() != 3)
  {
    error = "DisplacementArray '" + arrayName + "' has " + std::to_string(array->GetNumberOfComponents()) +
      " component(s); a displacement needs 3";
  }
  return error.empty() ? array : nullptr;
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
  std::vector<char> prescribed = PrescribedNodes(mesh, ComputeLocks(mesh, in.Regions, in.NonTetFaces));
  std::vector<char> used(mesh.NumberOfPoints(), 0);
  MarkCellNodes(input, prescribed, used);
  std::vector<Vec3> displacement(mesh.NumberOfPoints());
  if (!ReadDisplacements(array, prescribed, used, displacement, error))
  {
    return fail(error);
  }

  MeshMotionOptions options;
  options.RigidLayers = this->RigidLayers;
  PseudoElasticOptions& solve = options.Solve;
  solve.Solver = static_cast<ElasticSolver>(this->Solver);
  solve.Tolerance = this->Tolerance;
  solve.MaxIterations = this->MaxIterations;
  solve.WarmStart = this->WarmStart;
  solve.StiffeningExponent = this->StiffeningExponent;
  solve.ParallelFor = vtkLocalRemeshConversion::SMPParallelFor();
  solve.Progress = vtkLocalRemeshConversion::ProgressCallback(this);
  const MeshMotionReport report = MoveMesh(mesh, prescribed, displacement, options);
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
  RecordMotion(output->GetFieldData(), report,
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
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
  os << indent << "WarmStart: " << this->WarmStart << "\n";
  os << indent << "StiffeningExponent: " << this->StiffeningExponent << "\n";
  os << indent << "RigidLayers: " << this->RigidLayers << "\n";
  os << indent << "RegionArray: " << this->RegionArray << "\n";
}
