/**
 * @class vtkRemoveDegenerateTets
 * @brief Removes the flat tets reconnection cannot fix (Moyle & Ventikos §2.3, §3.2).
 *
 * Classifies every tet as the quality stage does (same thresholds) and repairs
 * each degenerate one by the method of its type: Type I splits both crossing
 * diagonals and collapses the edge between the two new nodes (one new node, on
 * a diagonal, at its midpoint or the point nearest the other: TypeIBreakPoint);
 * Type II moves the node of the smallest NE onto its edge (split, then
 * collapse); Type III collapses the shortest apex edge toward the basal node;
 * Type IV collapses the shortest edge to its midpoint (or toward a locked end).
 * Each repair is checked before it is made (exact orientation, locked faces
 * and nodes, fit) and made only when the cavity's minimum quality (Objective)
 * rises; when the type's own repair fails the others are tried (TryAllRepairs:
 * all, the best is made), then any collapse of a free node of the tet, then
 * (beyond the paper) an edge of it split with a new node at the point that
 * maximises the minimum quality around it, or else a free node of it moved
 * along one of its edges or to its best point. Passes
 * repeat, with a reconnection pass between them (ReconnectBetweenPasses),
 * until none is left or a pass changes nothing.
 *
 * Boundary faces, region interfaces (RegionArray) and faces next to non-tet
 * cells never change, nor do their nodes. Every point and cell array is
 * carried: new and moved nodes interpolate along the edge they were placed on,
 * or in the tet that contained their position, new cells inherit from the
 * cell they replace. Added arrays: NodeOrigin (point: 0 kept, 1 created,
 * 2 moved), OriginalPointId (point: input id, -1 for created) and RepairType
 * (cell: 1-4 the repair that made it, 5 a node of it moved, 6 an edge split at
 * the best point (the last resorts), 7 a reconnection pass, 10 a tangled
 * cavity refilled, 0 untouched). Inverted and flat tets are untangled first
 * (Core/Repair/Untangling.h).
 */
#ifndef vtkRemoveDegenerateTets_h
#define vtkRemoveDegenerateTets_h

#include "LocalRemeshFiltersModule.h"
#include "vtkLocalRemeshProperties.h"
#include "vtkLocalRemeshStage.h"

#include <string>

class LOCALREMESHFILTERS_EXPORT vtkRemoveDegenerateTets : public vtkLocalRemeshStage
{
public:
  static vtkRemoveDegenerateTets* New();
  vtkTypeMacro(vtkRemoveDegenerateTets, vtkLocalRemeshStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Classification thresholds, as in Compute EE/NE Quality (§3.2 defaults).
  vtkLocalRemeshThresholdProperties;
  ///@}

  /// The quality a repair must raise.
  vtkLocalRemeshObjectiveProperty;

  /// Type I's break point.
  enum BreakPointType
  {
    MIDPOINT = 0,
    NEAREST = 1
  };
  vtkLocalRemeshRemovalProperties;

  /// Leave the mesh as it is and add, for every tet with EAS below
  /// EASThreshold, what each repair would give it (the experiment of §3.2,
  /// Table 2): cell arrays RepairQualityBefore and RepairQualityTypeI .. IV,
  /// minimum Objective over the tets the repairs touch, before and after each
  /// (NaN where the repair cannot be made, and for the other tets).
  vtkSetMacro(CompareRepairs, bool);
  vtkGetMacro(CompareRepairs, bool);
  vtkBooleanMacro(CompareRepairs, bool);

protected:
  vtkRemoveDegenerateTets();
  ~vtkRemoveDegenerateTets() override = default;
  bool RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool seam) override;

  // (defaults: the core's, set in the constructor; zero until then)
  vtkLocalRemeshThresholdMembers;
  vtkLocalRemeshObjectiveMember;
  vtkLocalRemeshRemovalMembers;
  bool CompareRepairs = false;

private:
  vtkRemoveDegenerateTets(const vtkRemoveDegenerateTets&) = delete;
  void operator=(const vtkRemoveDegenerateTets&) = delete;
};

#endif
