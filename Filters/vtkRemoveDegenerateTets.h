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
  vtkSetClampMacro(SEThreshold, double, 0.0, 1.0);
  vtkGetMacro(SEThreshold, double);
  vtkSetClampMacro(NEThreshold, double, 0.0, 1.0);
  vtkGetMacro(NEThreshold, double);
  vtkSetClampMacro(EASThreshold, double, 0.0, 1.0);
  vtkGetMacro(EASThreshold, double);
  vtkSetClampMacro(EEThreshold, double, 0.0, 1.0);
  vtkGetMacro(EEThreshold, double);
  ///@}

  /// The quality a repair must raise (0 EAS, 1 SF, 2 NSR, 3 min sine).
  vtkSetClampMacro(Objective, int, 0, 3);
  vtkGetMacro(Objective, int);

  enum BreakPointType
  {
    MIDPOINT = 0,
    NEAREST = 1
  };
  vtkSetClampMacro(TypeIBreakPoint, int, MIDPOINT, NEAREST);
  vtkGetMacro(TypeIBreakPoint, int);

  vtkSetMacro(TryAllRepairs, bool);
  vtkGetMacro(TryAllRepairs, bool);
  vtkBooleanMacro(TryAllRepairs, bool);

  vtkSetClampMacro(MaxPasses, int, 1, 100);
  vtkGetMacro(MaxPasses, int);
  /// Beyond the paper: tets that are not degenerate but have EAS below this
  /// are lifted by the repairs that need no type (0: off).
  vtkSetClampMacro(PolishBelow, double, 0.0, 1.0);
  vtkGetMacro(PolishBelow, double);
  /// Beyond the paper: the reconnections may flip edges of planar boundary patches (0: off).
  vtkSetMacro(FlipPlanarBoundary, bool);
  vtkGetMacro(FlipPlanarBoundary, bool);

  /// When no repair of a tet raises its cavity's minimum quality alone, try
  /// the repairs together with the reconnection of their neighbourhood (on a
  /// copy) and make the best that raises the minimum then.
  vtkSetMacro(ReconnectEachRepair, bool);
  vtkGetMacro(ReconnectEachRepair, bool);
  vtkBooleanMacro(ReconnectEachRepair, bool);

  vtkSetMacro(ReconnectBetweenPasses, bool);
  vtkGetMacro(ReconnectBetweenPasses, bool);
  vtkBooleanMacro(ReconnectBetweenPasses, bool);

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
  double SEThreshold{}, NEThreshold{}, EASThreshold{}, EEThreshold{};
  int Objective{};
  int TypeIBreakPoint{};
  bool TryAllRepairs{};
  int MaxPasses{};
  double PolishBelow{};
  bool FlipPlanarBoundary{};
  bool ReconnectBetweenPasses{};
  bool ReconnectEachRepair{};
  bool CompareRepairs = false;

private:
  vtkRemoveDegenerateTets(const vtkRemoveDegenerateTets&) = delete;
  void operator=(const vtkRemoveDegenerateTets&) = delete;
};

#endif
