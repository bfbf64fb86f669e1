/**
 * @class vtkPseudoElasticDeform
 * @brief Moves a tet mesh with its boundary: the pseudo-elastic mesh motion of
 * Moyle & Ventikos §2.4.
 *
 * The displacement of every node on the boundary, on a region interface
 * (RegionArray) or on a face next to a non-tet cell is prescribed by a point
 * vector array (the input array to process 0, DisplacementArray); the others
 * are solved for by P1 linear elasticity with Poisson's ratio 0 (the paper's
 * solid model is hyper-elastic; linear is what this does). Nodes within
 * RigidLayers element layers of a moving boundary move with it, rigidly when
 * that boundary patch moves rigidly. The output is the input with the moved
 * points (double precision; prescribed nodes exactly at x + d), connectivity
 * and every array unchanged, plus the point array MeshDisplacement and field
 * data DeformIterations, DeformResidual, DeformSeconds, DeformSolver,
 * RigidNodes, RelaxedNodes and InvertedTets (before, after). Beyond the paper,
 * RelaxBelow relaxes the free nodes at tets the motion degraded (Motion/Relaxation.h). Bad input or a solve that does
 * not converge: an error, and the input passed through unchanged.
 */
#ifndef vtkPseudoElasticDeform_h
#define vtkPseudoElasticDeform_h

#include "LocalRemeshFiltersModule.h"
#include "vtkLocalRemeshProperties.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <string>

class LOCALREMESHFILTERS_EXPORT vtkPseudoElasticDeform : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkPseudoElasticDeform* New();
  vtkTypeMacro(vtkPseudoElasticDeform, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SolverType
  {
    AUTOMATIC = 0,
    CONJUGATE_GRADIENT = 1,
    DIRECT = 2
  };
  /// Automatic: Direct below DirectBelow free nodes, CG above (measured).
  vtkSetClampMacro(Solver, int, AUTOMATIC, DIRECT);
  vtkGetMacro(Solver, int);

  /// Relative residual |b - Ax| / |b| at which CG stops.
  vtkSetClampMacro(Tolerance, double, 1e-14, 0.1);
  vtkGetMacro(Tolerance, double);

  vtkSetClampMacro(MaxIterations, int, 1, 100000);
  vtkGetMacro(MaxIterations, int);

  /// CG starts from the displacement array's values at the free nodes.
  vtkSetMacro(WarmStart, bool);
  vtkGetMacro(WarmStart, bool);
  vtkBooleanMacro(WarmStart, bool);

  /// chi: each element's stiffness times (V_mean / |V|)^chi (0: off).
  vtkSetClampMacro(StiffeningExponent, double, 0.0, 3.0);
  vtkGetMacro(StiffeningExponent, double);

  /// The motion's rigid layers, relaxation and reach.
  vtkLocalRemeshMotionProperties;

  /// CG's preconditioner: localremesh::CGPreconditioner (3: automatic).
  vtkSetClampMacro(Preconditioner, int, 0, 3);
  vtkGetMacro(Preconditioner, int);

  /// Cell array whose value changes across region interfaces; empty or "(none)" for none.
  vtkSetStdStringFromCharMacro(RegionArray);
  vtkGetCharFromStdStringMacro(RegionArray);

protected:
  vtkPseudoElasticDeform();
  ~vtkPseudoElasticDeform() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// One serial run on one mesh.
  bool RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output);
  /// The chosen DisplacementArray: a 3-component point array, or null with `error`.
  vtkDataArray* DisplacementArray(vtkUnstructuredGrid* input, std::string& error);

  // (defaults: the core's, set in the constructor)
  int Solver;
  double Tolerance;
  int MaxIterations;
  bool WarmStart;
  double StiffeningExponent;
  vtkLocalRemeshMotionMembers;
  int Preconditioner;
  std::string RegionArray;

private:
  vtkPseudoElasticDeform(const vtkPseudoElasticDeform&) = delete;
  void operator=(const vtkPseudoElasticDeform&) = delete;
};

#endif
