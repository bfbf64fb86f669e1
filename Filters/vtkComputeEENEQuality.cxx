#include "vtkComputeEENEQuality.h"

#include "vtkLocalRemeshConversion.h"
#include "vtkLocalRemeshFieldData.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLocalRemeshSeams.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "Quality/QualitySummary.h"

#include <algorithm>
#include <string>

namespace
{
using localremesh::kNumberOfQualityMeasures;
using localremesh::kQualityMeasures;

/// The cell arrays written: the measures (kQualityMeasures' order), the type,
/// and the two flags of the distance measures.
struct QualityArrays
{
  vtkNew<vtkDoubleArray> Measures[kNumberOfQualityMeasures];
  vtkNew<vtkIntArray> Types;
  vtkNew<vtkUnsignedCharArray> NFReal;
  vtkNew<vtkUnsignedCharArray> EECrossing; // the Type I criterion beside EE

  explicit QualityArrays(vtkIdType cells)
  {
    for (int m = 0; m < kNumberOfQualityMeasures; ++m)
    {
      this->Measures[m]->SetName(kQualityMeasures[m].Name);
      this->Measures[m]->SetNumberOfValues(cells);
    }
    this->Types->SetName("DegenerateType");
    this->NFReal->SetName("NFReal");
    this->EECrossing->SetName("EECrossing");
    this->Types->SetNumberOfValues(cells);
    this->NFReal->SetNumberOfValues(cells);
    this->EECrossing->SetNumberOfValues(cells);
  }
  void Set(vtkIdType c, const localremesh::TetRating& r)
  {
    for (int m = 0; m < kNumberOfQualityMeasures; ++m)
    {
      this->Measures[m]->SetValue(c, r.Quality.*kQualityMeasures[m].Field);
    }
    this->Types->SetValue(c, r.Type);
    this->NFReal->SetValue(c, r.Quality.NFDetail.ProjectsInside ? 1 : 0);
    this->EECrossing->SetValue(c, r.Quality.EEDetail.Crossing ? 1 : 0);
  }
  void SetNonTet(vtkIdType c)
  {
    localremesh::TetRating none; // all measures 0
    none.Type = localremesh::NotATet;
    this->Set(c, none);
  }
  void AddTo(vtkCellData* cd)
  {
    for (auto& array : this->Measures)
    {
      cd->AddArray(array);
    }
    cd->AddArray(this->NFReal);
    cd->AddArray(this->EECrossing);
    cd->SetScalars(this->Types);
  }
};

}

vtkStandardNewMacro(vtkComputeEENEQuality);

vtkComputeEENEQuality::vtkComputeEENEQuality()
{
  const localremesh::ClassificationThresholds t;
  this->SEThreshold = t.SE;
  this->NEThreshold = t.NE;
  this->EASThreshold = t.EAS;
  this->EEThreshold = t.EE;
}

int vtkComputeEENEQuality::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // per cell: under MPI only the field data's figures are the whole mesh's
  const bool ok = vtkLocalRemeshSeams::RunOnPieces(vtkMultiProcessController::GetGlobalController(), 0,
    vtkUnstructuredGrid::GetData(inputVector[0]), vtkUnstructuredGrid::GetData(outputVector),
    [this](vtkUnstructuredGrid* in, vtkUnstructuredGrid* out, bool) { return this->RunPiece(in, out); });
  return ok ? 1 : 0;
}

bool vtkComputeEENEQuality::RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output)
{
  output->ShallowCopy(input);
  const vtkIdType numberOfCells = input->GetNumberOfCells();
  if (numberOfCells == 0)
  {
    return true;
  }

  std::vector<localremesh::Vec3> points;
  std::string error;
  if (!vtkLocalRemeshConversion::CopyPoints(input, points, error) ||
    !vtkLocalRemeshConversion::CheckConnectivity(input, error))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return false;
  }
  // The quality of any cells can be rated, but the other stages refuse tets
  // that do not form a mesh: say so here, where a user looks first.
  const std::string problem =
    this->CheckConformity ? vtkLocalRemeshConversion::ConformityProblem(input) : std::string();
  if (!problem.empty())
  {
    vtkWarningMacro(<< "the tetrahedra do not form a valid mesh: " << problem
                    << "; Reconnect, Remove Degenerate Tets and Local Remesh will refuse this input");
  }

  QualityArrays arrays(numberOfCells);
  const localremesh::ClassificationThresholds thresholds = { this->SEThreshold,
    this->NEThreshold, this->EASThreshold, this->EEThreshold };
  vtkSMPThreadLocal<localremesh::QualitySummary> summaries;
  vtkSMPThreadLocalObject<vtkIdList> cellPoints;
  auto computeRange = [&](vtkIdType begin, vtkIdType end) {
    vtkIdList* ids = cellPoints.Local();
    localremesh::QualitySummary& summary = summaries.Local();
    for (vtkIdType c = begin; c < end; ++c)
    {
      if (input->GetCellType(c) != VTK_TETRA)
      {
        arrays.SetNonTet(c);
        summary.AddNonTet();
        continue;
      }
      vtkIdType npts;
      const vtkIdType* pts;
      input->GetCellPoints(c, npts, pts, ids);
      const localremesh::Vec3 p[4] = { points[pts[0]], points[pts[1]], points[pts[2]], points[pts[3]] };
      const localremesh::TetRating rating = localremesh::RateTet(p, thresholds);
      arrays.Set(c, rating);
      summary.Add(rating);
    }
  };

  // Blocks, so that progress is reported and an abort is honoured.
  const vtkIdType blocks = std::min<vtkIdType>(20, numberOfCells);
  for (vtkIdType b = 0; b < blocks && !this->GetAbortExecute(); ++b)
  {
    vtkSMPTools::For(numberOfCells * b / blocks, numberOfCells * (b + 1) / blocks, computeRange);
    this->UpdateProgress(0.95 * (b + 1) / blocks);
  }
  if (this->GetAbortExecute())
  {
    output->Initialize();
    return true;
  }
  localremesh::QualitySummary whole;
  for (const localremesh::QualitySummary& summary : summaries)
  {
    whole.Merge(summary);
  }

  arrays.AddTo(output->GetCellData());
  vtkLocalRemeshFieldData::AddSummary(output->GetFieldData(), localremesh::api::QualityRecords(whole, thresholds));

  this->UpdateProgress(1.0);
  return true;
}

void vtkComputeEENEQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkLocalRemeshProperties::PrintThresholds(os, indent, this);
  os << indent << "CheckConformity: " << this->CheckConformity << "\n";
}
