#include "vtkLocalRemeshStage.h"

#include "vtkLocalRemeshFieldData.h"

#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkUnstructuredGrid.h"

#include "Base/ThreadScratch.h"

int vtkLocalRemeshStage::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const localremesh::ScratchRun scratch; // (freed when the run ends)
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!this->CanRunOn(controller))
  {
    return 0;
  }
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  const bool ok = vtkLocalRemeshSeams::RunOnPieces(controller, this->SeamRings,
    vtkUnstructuredGrid::GetData(inputVector[0]), output,
    [this](vtkUnstructuredGrid* in, vtkUnstructuredGrid* out, bool seam) {
      if (in->GetNumberOfCells() == 0)
      {
        out->ShallowCopy(in); // (an empty piece: nothing to edit)
        return true;
      }
      return this->RunPiece(in, out, seam);
    });
  // after the seams' phase: what is left in the whole mesh
  if (ok)
  {
    vtkLocalRemeshFieldData::WarnWhatIsLeft(this, output->GetFieldData(), controller);
  }
  this->UpdateProgress(1.0);
  return ok ? 1 : 0;
}

void vtkLocalRemeshStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RegionArray: " << this->RegionArray << "\n";
  os << indent << "SeamRings: " << this->SeamRings << "\n";
}
