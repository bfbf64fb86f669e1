/**
 * @class vtkComputeEENEQuality
 * @brief Quality measures and Type I-IV classification of tetrahedra (Moyle & Ventikos §2.1, §2.3).
 *
 * Writes, per cell, the paper's shape measures SF, NSR, QS (Eqs. 1-3; also
 * QSNormalized, V/l_rms^3 scaled to 1 for the regular tet), EAS (Eq. 4, with
 * dihedral angles), the min/max dihedral angles in degrees, the new length
 * measures EE and NE (Eqs. 5-6), SE and NF, all four divided by the tet's
 * mean edge length, NFReal, and DegenerateType (0 fine, 1-4 Type I-IV,
 * 5 inverted, -1 not a tetrahedron), which becomes the active scalars.
 * Field data holds the count of each type and min/mean/max/count per measure.
 * Non-tet cells pass through with DegenerateType -1 and zero measures.
 */
#ifndef vtkComputeEENEQuality_h
#define vtkComputeEENEQuality_h

#include "LocalRemeshFiltersModule.h"
#include "vtkLocalRemeshProperties.h"
#include "vtkUnstructuredGridAlgorithm.h"

class LOCALREMESHFILTERS_EXPORT vtkComputeEENEQuality : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkComputeEENEQuality* New();
  vtkTypeMacro(vtkComputeEENEQuality, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Classification thresholds, as fractions of the mean edge length (EAS is
  /// dimensionless). Defaults: the optimised values of §3.2.
  vtkLocalRemeshThresholdProperties;
  /// Warn when the tets do not form a conforming mesh (a face of three or more
  /// tets), as the other stages refuse such input. On by default; off saves
  /// matching every face (about a third of the pass) where the input is known
  /// to be a mesh, such as another stage's output in a loop.
  vtkSetMacro(CheckConformity, bool);
  vtkGetMacro(CheckConformity, bool);
  vtkBooleanMacro(CheckConformity, bool);
  ///@}

protected:
  vtkComputeEENEQuality();
  ~vtkComputeEENEQuality() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// One serial run on one mesh.
  bool RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output);

  // (defaults: the core's, set in the constructor)
  vtkLocalRemeshThresholdMembers;
  bool CheckConformity = true;

private:
  vtkComputeEENEQuality(const vtkComputeEENEQuality&) = delete;
  void operator=(const vtkComputeEENEQuality&) = delete;
};

#endif
