/**
 * @class vtkLocalRemeshStage
 * @brief What the stages that edit a mesh piece by piece share: the region
 * array that locks interfaces, and the run on every piece then on the seams.
 *
 * RequestData runs RunPiece on the input (under MPI: on every rank's piece,
 * then on the layer of SeamRings node rings around the cuts, gathered on rank
 * 0: vtkLocalRemeshSeams.h) and warns in ParaView's way of what is left in the
 * whole mesh (vtkLocalRemeshFieldData::WarnWhatIsLeft).
 */
#ifndef vtkLocalRemeshStage_h
#define vtkLocalRemeshStage_h

#include "LocalRemeshFiltersModule.h"
#include "vtkLocalRemeshSeams.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <string>

class vtkMultiProcessController;

class LOCALREMESHFILTERS_EXPORT vtkLocalRemeshStage : public vtkUnstructuredGridAlgorithm
{
public:
  vtkTypeMacro(vtkLocalRemeshStage, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// A cell array whose value changes across region interfaces (which then
  /// stay as they are); empty or "(none)": one region.
  vtkSetStdStringFromCharMacro(RegionArray);
  vtkGetCharFromStdStringMacro(RegionArray);

  /// Under MPI (a partitioned mesh, one piece per rank): node rings either
  /// side of the cut between pieces that the second phase gathers on rank 0
  /// and repairs as one mesh (see vtkLocalRemeshSeams.h); 0 leaves the cut's
  /// faces as they are. Serial runs ignore it.
  vtkSetClampMacro(SeamRings, int, 0, 16);
  vtkGetMacro(SeamRings, int);

protected:
  vtkLocalRemeshStage() = default;
  ~vtkLocalRemeshStage() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// One serial run on one mesh with cells; `seam`: on the layer of vtkLocalRemeshSeams.
  virtual bool RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool seam) = 0;
  /// Whether the stage can run on these processes (false: it has said why).
  virtual bool CanRunOn(vtkMultiProcessController*) { return true; }

  std::string RegionArray;
  int SeamRings = vtkLocalRemeshSeams::kDefaultRings;

private:
  vtkLocalRemeshStage(const vtkLocalRemeshStage&) = delete;
  void operator=(const vtkLocalRemeshStage&) = delete;
};

#endif
