/**
 * @class vtkCheckMeshInvariants
 * @brief Checks that a stage kept its promises: compares a mesh before and after.
 *
 * Input 0 is the stage's input, input 1 its output. Checked: the output's tets
 * are conforming; no tet is inverted or flat that was not so in the input
 * (exact orientation test); the total volume is the input's (relative
 * VolumeTolerance); the locked surface (boundary, region interfaces of
 * RegionArray, faces next to non-tet cells) is identical, corner coordinates
 * bit for bit (but for planar boundary patches triangulated otherwise, with
 * PlanarPatchesMayChange); kept nodes did not move unless AllowMovedNodes; every point and
 * cell array of the input is in the output. Output node i is input node i,
 * or, when the output has a point array named by OriginalPointIdArray, the
 * input node it names (-1: new). The output is input 1 with field data:
 * InvariantsPassed (1/0), InvariantViolations (text), NodeChanges (kept,
 * moved, created, deleted), Volume (before, after), InvertedTets (before,
 * after). Violations are also reported as a warning.
 */
#ifndef vtkCheckMeshInvariants_h
#define vtkCheckMeshInvariants_h

#include "LocalRemeshFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <string>

class LOCALREMESHFILTERS_EXPORT vtkCheckMeshInvariants : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkCheckMeshInvariants* New();
  vtkTypeMacro(vtkCheckMeshInvariants, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(RegionArray);
  vtkGetCharFromStdStringMacro(RegionArray);
  vtkSetStdStringFromCharMacro(OriginalPointIdArray);
  vtkGetCharFromStdStringMacro(OriginalPointIdArray);
  vtkSetMacro(AllowMovedNodes, bool);
  vtkGetMacro(AllowMovedNodes, bool);
  vtkSetClampMacro(VolumeTolerance, double, 0.0, 1.0);
  vtkGetMacro(VolumeTolerance, double);
  vtkSetMacro(PlanarPatchesMayChange, bool);
  vtkGetMacro(PlanarPatchesMayChange, bool);

protected:
  vtkCheckMeshInvariants();
  ~vtkCheckMeshInvariants() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string RegionArray;
  std::string OriginalPointIdArray = "OriginalPointId";
  bool AllowMovedNodes = false;
  double VolumeTolerance; // (default: the core's, set in the constructor)
  bool PlanarPatchesMayChange = false;

private:
  vtkCheckMeshInvariants(const vtkCheckMeshInvariants&) = delete;
  void operator=(const vtkCheckMeshInvariants&) = delete;
};

#endif
