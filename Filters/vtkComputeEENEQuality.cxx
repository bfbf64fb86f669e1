#include "vtkComputeEENEQuality.h"

#include "vtkLocalRemeshConversion.h"
#include "vtkLocalRemeshFieldData.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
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

#include "Base/RunningStatistics.h"
#include "Quality/DegenerateClassification.h"
#include "Quality/Predicates.h"
#include "Quality/TetQuality.h"

#include <algorithm>
#include <string>

namespace
{
using localremesh::TetQuality;

// The cell arrays written, in order, and where each comes from.
struct MeasureColumn
{
  const char* Name;
  double TetQuality::*Field;
};
constexpr MeasureColumn kMeasures[] = {
  { "SF", &TetQuality::SF },
  { "NSR", &TetQuality::NSR },
  { "QS", &TetQuality::QS },
  { "QSNormalized", &TetQuality::QSNormalized },
  { "EAS", &TetQuality::EAS },
  { "MinDihedralAngle", &TetQuality::MinDihedral },
  { "MaxDihedralAngle", &TetQuality::MaxDihedral },
  { "EE", &TetQuality::EE },
  { "NE", &TetQuality::NE },
  { "SE", &TetQuality::SE },
  { "NF", &TetQuality::NF },
};
constexpr int kNumberOfMeasures = sizeof(kMeasures) / sizeof(kMeasures[0]);
constexpr int kNumberOfTypes = 7; // -1 .. 5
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

  vtkNew<vtkDoubleArray> measures[kNumberOfMeasures];
  for (int m = 0; m < kNumberOfMeasures; ++m)
  {
    measures[m]->SetName(kMeasures[m].Name);
    measures[m]->SetNumberOfValues(numberOfCells);
  }
  vtkNew<vtkIntArray> types;
  types->SetName("DegenerateType");
  types->SetNumberOfValues(numberOfCells);
  vtkNew<vtkUnsignedCharArray> nfReal;
  nfReal->SetName("NFReal");
  nfReal->SetNumberOfValues(numberOfCells);
  vtkNew<vtkUnsignedCharArray> eeCrossing; // the Type I criterion beside EE
  eeCrossing->SetName("EECrossing");
  eeCrossing->SetNumberOfValues(numberOfCells);

  const localremesh::ClassificationThresholds thresholds = { this->SEThreshold,
    this->NEThreshold, this->EASThreshold, this->EEThreshold };
  // Statistics over the tetrahedra (non-tet cells are left out), per thread.
  struct Summary
  {
    localremesh::RunningStatistics Measures[kNumberOfMeasures];
    vtkIdType Counts[kNumberOfTypes] = {};
  };
  vtkSMPThreadLocal<Summary> summaries;
  vtkSMPThreadLocalObject<vtkIdList> cellPoints;
  auto computeRange = [&](vtkIdType begin, vtkIdType end) {
    vtkIdList* ids = cellPoints.Local();
    Summary& summary = summaries.Local();
    for (vtkIdType c = begin; c < end; ++c)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      input->GetCellPoints(c, npts, pts, ids);
      if (input->GetCellType(c) != VTK_TETRA)
      {
        for (auto& array : measures)
        {
          array->SetValue(c, 0.0);
        }
        types->SetValue(c, localremesh::NotATet);
        nfReal->SetValue(c, 0);
        eeCrossing->SetValue(c, 0);
        ++summary.Counts[0];
        continue;
      }
      localremesh::Vec3 p[4];
      for (int i = 0; i < 4; ++i)
      {
        p[i] = points[pts[i]];
      }
      const TetQuality q = localremesh::ComputeTetQuality(p);
      for (int m = 0; m < kNumberOfMeasures; ++m)
      {
        measures[m]->SetValue(c, q.*kMeasures[m].Field);
        summary.Measures[m].Add(q.*kMeasures[m].Field);
      }
      const int orientation = localremesh::Orient3D(p[0], p[1], p[2], p[3]);
      const int type = localremesh::Classify(q, orientation, thresholds);
      types->SetValue(c, type);
      ++summary.Counts[type + 1];
      nfReal->SetValue(c, q.NFDetail.ProjectsInside ? 1 : 0);
      eeCrossing->SetValue(c, q.EEDetail.Crossing ? 1 : 0);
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

  localremesh::RunningStatistics statistics[kNumberOfMeasures];
  vtkIdType counts[kNumberOfTypes] = {};
  for (const Summary& summary : summaries)
  {
    for (int m = 0; m < kNumberOfMeasures; ++m)
    {
      statistics[m].Merge(summary.Measures[m]);
    }
    for (int i = 0; i < kNumberOfTypes; ++i)
    {
      counts[i] += summary.Counts[i];
    }
  }

  vtkCellData* cd = output->GetCellData();
  for (auto& array : measures)
  {
    cd->AddArray(array);
  }
  cd->AddArray(nfReal);
  cd->AddArray(eeCrossing);
  cd->SetScalars(types);

  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkIdTypeArray> countArray;
  countArray->SetName("DegenerateTypeCounts");
  countArray->SetNumberOfComponents(kNumberOfTypes);
  const char* countNames[kNumberOfTypes] = { "NotATet", "Fine", "TypeI", "TypeII", "TypeIII",
    "TypeIV", "Inverted" };
  for (int i = 0; i < kNumberOfTypes; ++i)
  {
    countArray->SetComponentName(i, countNames[i]);
  }
  countArray->InsertNextTypedTuple(counts);
  fd->AddArray(countArray);

  for (int m = 0; m < kNumberOfMeasures; ++m)
  {
    const auto& st = statistics[m];
    const bool any = st.Count > 0;
    vtkLocalRemeshFieldData::AddTuple(fd, (std::string(kMeasures[m].Name) + "Statistics").c_str(),
      { "Minimum", "Mean", "Maximum", "Count" },
      { any ? st.Min : 0.0, st.Mean(), any ? st.Max : 0.0, static_cast<double>(st.Count) });
  }
  vtkLocalRemeshFieldData::AddTuple(fd, "ClassificationThresholds", { "SE", "NE", "EAS", "EE" },
    { this->SEThreshold, this->NEThreshold, this->EASThreshold, this->EEThreshold });

  this->UpdateProgress(1.0);
  return true;
}

void vtkComputeEENEQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SEThreshold: " << this->SEThreshold << "\n";
  os << indent << "NEThreshold: " << this->NEThreshold << "\n";
  os << indent << "EASThreshold: " << this->EASThreshold << "\n";
  os << indent << "EEThreshold: " << this->EEThreshold << "\n";
  os << indent << "CheckConformity: " << this->CheckConformity << "\n";
}
