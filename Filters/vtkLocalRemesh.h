/**
 * @class vtkLocalRemesh
 * @brief The whole local remeshing workflow (Moyle & Ventikos §3.1, Fig. 11), iterated.
 *
 * Reconnects the whole mesh (as vtkReconnectDPFlips), then repeats, while
 * anything changes: remove the degenerate tets (as vtkRemoveDegenerateTets),
 * keep the mesh size (split edges longer than SplitAbove times their target
 * length, Fig. 4, and collapse edges shorter than CollapseBelow times it toward
 * one end, Fig. 5, under the rules of every repair), and reconnect where those
 * changed the mesh. The stages share one core mesh, adjacency and set of locks.
 *
 * The target edge length per node comes from SizeArray, or, without one, from
 * the input (mean length of the edges at each node); it is written as the
 * point array TargetSize, so the next step of a loop passes it back as
 * SizeArray and the mesh keeps the size it was made with.
 *
 * Output as vtkRemoveDegenerateTets (kept nodes bit for bit in input order,
 * then new ones; NodeOrigin, OriginalPointId, RepairType: 1-7 as there, 8 a long
 * edge split, 9 a short edge collapsed), plus TargetSize; field data sums up
 * before and after (counts per type, minimum quality, node changes, seconds per
 * stage), also shown in ParaView's output messages. With DisplacementArray it
 * is the whole loop step: the motion of Pseudo-Elastic Deform in Substeps
 * parts, remeshed after each (Remesh/MoveAndRemesh.h).
 */
#ifndef vtkLocalRemesh_h
#define vtkLocalRemesh_h

#include "LocalRemeshFiltersModule.h"
#include "vtkLocalRemeshProperties.h"
#include "vtkLocalRemeshStage.h"

#include <string>
#include <vector>

class LOCALREMESHFILTERS_EXPORT vtkLocalRemesh : public vtkLocalRemeshStage
{
public:
  static vtkLocalRemesh* New();
  vtkTypeMacro(vtkLocalRemesh, vtkLocalRemeshStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Reconnection (vtkReconnectDPFlips' properties). Objective is also what
  /// the repairs and size changes must not lower.
  vtkLocalRemeshObjectiveProperty;
  vtkLocalRemeshReconnectionProperties;
  ///@}

  ///@{
  /// Degenerate removal (vtkRemoveDegenerateTets' properties).
  vtkLocalRemeshThresholdProperties;
  vtkLocalRemeshRemovalProperties;
  ///@}

  ///@{
  /// Size control: on/off, the point array of target edge lengths (empty or
  /// "(none)": computed from the input), and the band outside which edges are
  /// split or collapsed (multiples of the target; SplitAbove must be at least
  /// twice CollapseBelow, so that the halves of a split edge are not collapsed).
  vtkSetMacro(KeepSize, bool);
  vtkGetMacro(KeepSize, bool);
  /// With SizeArray (none): the targets from the mesh even when the input has TargetSize.
  vtkSetMacro(SizeFromMesh, bool);
  vtkGetMacro(SizeFromMesh, bool);
  vtkSetStdStringFromCharMacro(SizeArray);
  vtkGetCharFromStdStringMacro(SizeArray);
  vtkSetClampMacro(SplitAbove, double, 1.0, 10.0);
  vtkGetMacro(SplitAbove, double);
  vtkSetClampMacro(CollapseBelow, double, 0.0, 1.0);
  vtkGetMacro(CollapseBelow, double);
  /// Beyond the paper, off by default: a split that would lower the local
  /// minimum at its edge's midpoint places its new node for quality within its
  /// star (existing nodes never move).
  vtkSetMacro(PlaceNewNodes, bool);
  vtkGetMacro(PlaceNewNodes, bool);
  vtkBooleanMacro(PlaceNewNodes, bool);
  ///@}

  ///@{
  /// The motion inside the step (empty or "(none)": none, the input is the
  /// moved mesh): a point array of 3 components that prescribes each boundary
  /// and interface node's displacement (as Pseudo-Elastic Deform's
  /// DisplacementArray), applied in Substeps parts (0: automatic, as many as
  /// keep each part's motion from inverting tets, up to 16) with the
  /// pseudo-elastic motion (RigidLayers, RelaxBelow and MotionReach as Pseudo-Elastic
  /// Deform's, the solver's defaults) and Local Remesh after each. One process only.
  vtkSetStdStringFromCharMacro(DisplacementArray);
  vtkGetCharFromStdStringMacro(DisplacementArray);
  vtkSetClampMacro(Substeps, int, 0, 16); // (kAutomaticSubsteps, kMostSubsteps: asserted)
  vtkGetMacro(Substeps, int);
  vtkLocalRemeshMotionProperties;
  ///@}

  /// Most rounds of remove, size, reconnect.
  vtkSetClampMacro(MaxIterations, int, 1, 20);
  vtkGetMacro(MaxIterations, int);

protected:
  vtkLocalRemesh();
  ~vtkLocalRemesh() override = default;
  bool RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool seam) override;
  /// DisplacementArray: one process only (the motion is one solve over the whole mesh).
  bool CanRunOn(vtkMultiProcessController* controller) override;
  /// The size array to read: SizeArray, or with (none) the input's TargetSize
  /// unless SizeFromMesh (none: from the mesh).
  std::string SizeArrayFor(vtkUnstructuredGrid* input) const;

  // (defaults: the core's, set in the constructor; zero until then)
  vtkLocalRemeshObjectiveMember;
  vtkLocalRemeshReconnectionMembers;
  vtkLocalRemeshThresholdMembers;
  vtkLocalRemeshRemovalMembers;
  bool KeepSize;
  bool SizeFromMesh = false;
  std::string SizeArray;
  double SplitAbove, CollapseBelow;
  bool PlaceNewNodes;
  int MaxIterations;
  std::string DisplacementArray;
  int Substeps;
  vtkLocalRemeshMotionMembers;

private:
  vtkLocalRemesh(const vtkLocalRemesh&) = delete;
  void operator=(const vtkLocalRemesh&) = delete;
};

#endif
