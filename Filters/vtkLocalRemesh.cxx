#include "vtkLocalRemesh.h"

#include "vtkLocalRemeshConversion.h"
#include "vtkLocalRemeshFieldData.h"
#include "vtkLocalRemeshOptions.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include "Api/InputProblems.h"
#include "Base/ThreadScratch.h"
#include "Remesh/LocalRemesh.h"
#include "Remesh/MoveAndRemesh.h"
#include "Size/TargetSize.h"

#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

vtkStandardNewMacro(vtkLocalRemesh);

// the header's clamp of Substeps
static_assert(localremesh::kAutomaticSubsteps == 0 && localremesh::kMostSubsteps == 16, "vtkLocalRemesh::SetSubsteps");

using vtkLocalRemeshFieldData::AddTuple;

// Defaults from the core's options: one source for each.
vtkLocalRemesh::vtkLocalRemesh()
{
  const localremesh::LocalRemeshOptions o;
  vtkLocalRemeshOptions::SetRemovalProperties(this, o.Removal);
  vtkLocalRemeshOptions::SetReconnectionProperties(this, o.Reconnection); // (its Objective last)
  this->KeepSize = o.KeepSize;
  this->SplitAbove = o.Size.SplitAbove;
  this->CollapseBelow = o.Size.CollapseBelow;
  this->PlaceNewNodes = o.Size.PlaceNewNodes;
  this->MaxIterations = o.MaxIterations;
  const localremesh::MoveAndRemeshOptions step;
  this->Substeps = step.Substeps;
  this->RigidLayers = step.Motion.RigidLayers;
  this->RelaxBelow = step.Motion.Relaxation.Below;
  this->MotionReach = step.Motion.Reach;
}

namespace
{
using localremesh::kTargetSizeArray;

bool IsNone(const std::string& name)
{
  return name.empty() || name == "(none)";
}

// The target edge length of every input node: the named point array (one
// component, finite and positive at every node of a tet), or the input's own.
bool TargetSizes(vtkUnstructuredGrid* input, const std::string& name, const localremesh::TetMesh& mesh,
  std::vector<double>& size, std::string& error)
{
  if (IsNone(name))
  {
    size = localremesh::MeshSizes(mesh);
    return true;
  }
  vtkDataArray* array = input->GetPointData()->GetArray(name.c_str());
  if (!array || array->GetNumberOfComponents() != 1)
  {
    error = localremesh::api::SizeArrayProblem(name);
    return false;
  }
  size.resize(mesh.NumberOfPoints());
  for (localremesh::Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    size[v] = array->GetComponent(v, 0);
  }
  error = localremesh::api::CheckTargetSizes(name, mesh, size);
  return error.empty();
}

std::int64_t Degenerate(const localremesh::MeshSummary& s)
{
  return s.Types[localremesh::TypeI + 1] + s.Types[localremesh::TypeII + 1] + s.Types[localremesh::TypeIII + 1] +
    s.Types[localremesh::TypeIV + 1];
}

/// The point array TargetSize of the output (`coreNodes`: WriteEditedMesh's),
/// for the next step of a loop.
void WriteTargetSizes(
  const std::vector<double>& size, const std::vector<localremesh::Index>& coreNodes, vtkUnstructuredGrid* output)
{
  vtkNew<vtkDoubleArray> target;
  target->SetName(kTargetSizeArray);
  target->SetNumberOfValues(static_cast<vtkIdType>(coreNodes.size()));
  for (std::size_t i = 0; i < coreNodes.size(); ++i)
  {
    target->SetValue(static_cast<vtkIdType>(i), size[coreNodes[i]]);
  }
  output->GetPointData()->RemoveArray(kTargetSizeArray); // the input's, carried: ours replaces it
  output->GetPointData()->AddArray(target);
}

/// The motion of the point array `name` in parts, Local Remesh after each;
/// false with `error` for a bad array or a solve that fails.
bool MoveAndRemesh(vtkUnstructuredGrid* input, const std::string& name, vtkLocalRemeshConversion::TetMeshInput& in,
  std::vector<double>& size, const localremesh::MoveAndRemeshOptions& options,
  const localremesh::StageContext& context, localremesh::MoveAndRemeshReport& step, std::string& error)
{
  vtkDataArray* array = input->GetPointData()->GetArray(name.c_str());
  std::vector<char> prescribed;
  std::vector<localremesh::Vec3> displacement;
  if (!array)
  {
    error = localremesh::api::NoDisplacementArrayProblem(name);
  }
  if (!array ||
    !vtkLocalRemeshConversion::IsDisplacementArray(array, vtkDataObject::FIELD_ASSOCIATION_POINTS, error) ||
    !vtkLocalRemeshConversion::ReadPrescribedMotion(input, in, array, prescribed, displacement, error))
  {
    return false;
  }
  step = localremesh::MoveAndRemesh(in, size, { prescribed, displacement }, options, context);
  if (!step.Motion.Solve.Converged && !step.Motion.Solve.Aborted)
  {
    error = "The pseudo-elastic solve of part " + std::to_string(step.Substeps + 1) + " failed: " + step.Motion.Solve.Error;
    return false;
  }
  return true;
}

/// The one line for ParaView's output messages.
std::string Summary(
  const localremesh::LocalRemeshReport& report, const vtkLocalRemeshConversion::NodeChanges& nodes, double seconds)
{
  std::ostringstream summary;
  summary << "Local Remesh: degenerate tets " << Degenerate(report.Before) << " -> " << Degenerate(report.After)
          << " (with an interior node: " << report.Before.DegenerateInterior << " -> "
          << report.After.DegenerateInterior << "), inverted " << report.Before.Types[localremesh::Inverted + 1]
          << " -> " << report.After.Types[localremesh::Inverted + 1] << ", min dihedral angle "
          << report.Before.MinDihedral << " -> " << report.After.MinDihedral << " deg; nodes moved / created / deleted "
          << nodes.Moved << " / " << nodes.Created << " / " << nodes.Deleted << "; " << report.Size.Splits
          << " long edges split, " << report.Size.Collapses << " short collapsed; " << report.Iterations
          << " iteration(s), " << seconds << " s (reconnect " << report.ReconnectSeconds << ", remove "
          << report.RemoveSeconds << ", size " << report.SizeSeconds << ")\n";
  return summary.str();
}
}

std::string vtkLocalRemesh::SizeArrayFor(vtkUnstructuredGrid* input) const
{
  vtkDataArray* carried = input->GetPointData()->GetArray(kTargetSizeArray);
  const bool useCarried = IsNone(this->SizeArray) && !this->SizeFromMesh && carried &&
    carried->GetNumberOfComponents() == 1;
  return useCarried ? kTargetSizeArray : this->SizeArray;
}

bool vtkLocalRemesh::CanRunOn(vtkMultiProcessController* controller)
{
  if (!IsNone(this->DisplacementArray) && controller && controller->GetNumberOfProcesses() > 1)
  {
    // (the motion is one solve over the whole mesh, the remeshing piece by piece)
    vtkErrorMacro(<< "DisplacementArray runs on one process; under MPI use Pseudo-Elastic Deform, then Local Remesh");
    return false;
  }
  return true;
}

bool vtkLocalRemesh::RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool seam)
{
  const auto start = std::chrono::steady_clock::now();
  const std::string band = localremesh::api::SizeBandProblem(this->SplitAbove, this->CollapseBelow);
  if (!band.empty())
  {
    vtkErrorMacro(<< band);
    return false;
  }
  vtkLocalRemeshConversion::TetMeshInput in;
  std::string error;
  std::vector<double> size;
  if (!vtkLocalRemeshConversion::ToTetMesh(input, this->RegionArray.c_str(), in, error) ||
    // the layer's targets: those of its nodes in the pieces (at the layer's
    // boundary its own sizes would miss the tets beyond)
    !TargetSizes(input, seam ? kTargetSizeArray : this->SizeArrayFor(input), in.Mesh, size, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }

  localremesh::LocalRemeshOptions options;
  options.Reconnection = vtkLocalRemeshOptions::Reconnection(this);
  // between passes: the same reconnection
  options.Removal = vtkLocalRemeshOptions::Removal(this, &options.Reconnection);
  options.KeepSize = this->KeepSize;
  options.Size.SplitAbove = this->SplitAbove;
  options.Size.CollapseBelow = this->CollapseBelow;
  options.Size.PlaceNewNodes = this->PlaceNewNodes;
  options.MaxIterations = this->MaxIterations;
  const localremesh::StageContext context = vtkLocalRemeshOptions::Context(this);
  const bool moving = !IsNone(this->DisplacementArray) && !seam;
  localremesh::MoveAndRemeshReport step; // (without the motion, only its Remesh)
  if (moving)
  {
    localremesh::MoveAndRemeshOptions motion;
    motion.Remesh = options;
    motion.Substeps = this->Substeps;
    motion.Motion.RigidLayers = this->RigidLayers;
    motion.Motion.Relaxation.Below = this->RelaxBelow;
    motion.Motion.Reach = this->MotionReach;
    if (!MoveAndRemesh(input, this->DisplacementArray, in, size, motion, context, step, error))
    {
      vtkErrorMacro(<< error);
      return false;
    }
  }
  else
  {
    step.Remesh = localremesh::RunLocalRemesh(in, size, options, context);
  }
  const localremesh::LocalRemeshReport& report = step.Remesh;

  std::vector<localremesh::Index> coreNodes;
  const vtkLocalRemeshConversion::NodeChanges nodes = vtkLocalRemeshConversion::WriteEditedMesh(
    input, in, output, &coreNodes, nullptr, moving);
  WriteTargetSizes(size, coreNodes, output);
  vtkLocalRemeshConversion::WriteSurfaceBounds(report.BoundedLeft, coreNodes, output);

  const vtkIdType nonTets = input->GetNumberOfCells() - static_cast<vtkIdType>(in.CellOfTet.size());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkLocalRemeshFieldData::AddSummary(output->GetFieldData(), localremesh::api::RemeshRecords(report, nodes, nonTets, seconds));
  std::string summary = Summary(report, nodes, seconds);
  if (moving)
  {
    vtkLocalRemeshFieldData::AddMotion(output->GetFieldData(), step.Motion, step.MotionSeconds);
    AddTuple(output->GetFieldData(), "Substeps", { "Parts", "InvertedByMotion" },
      { double(step.Substeps), double(step.InvertedByMotion) });
    summary.insert(summary.size() - 1, "; the motion in " + std::to_string(step.Substeps) + " part(s), " +
        std::to_string(step.MotionSeconds) + " s");
  }
  vtkOutputWindowDisplayText(summary.c_str());
  if (report.Aborted)
  {
    vtkWarningMacro("Local Remesh aborted; the output has the changes made until then.");
  }
  return true;
}

void vtkLocalRemesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Objective: " << this->Objective << "\n";
  vtkLocalRemeshProperties::PrintReconnection(os, indent, this);
  vtkLocalRemeshProperties::PrintThresholds(os, indent, this);
  vtkLocalRemeshProperties::PrintRemoval(os, indent, this);
  os << indent << "KeepSize: " << this->KeepSize << "\n";
  os << indent << "SizeArray: " << this->SizeArray << "\n";
  os << indent << "SizeFromMesh: " << this->SizeFromMesh << "\n";
  os << indent << "SplitAbove: " << this->SplitAbove << "\n";
  os << indent << "CollapseBelow: " << this->CollapseBelow << "\n";
  os << indent << "PlaceNewNodes: " << this->PlaceNewNodes << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "DisplacementArray: " << this->DisplacementArray << "\n";
  os << indent << "Substeps: " << this->Substeps << "\n";
  vtkLocalRemeshProperties::PrintMotion(os, indent, this);
}
