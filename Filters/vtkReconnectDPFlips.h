/**
 * @class vtkReconnectDPFlips
 * @brief Topological improvement without moving a node (Moyle & Ventikos §2.2, §3.1).
 *
 * Sweeps the tets whose quality (the Objective) is below each threshold of
 * ThresholdSweep in turn and replaces their neighbourhoods by better
 * connectivity: Shewchuk's edge removal (dynamic programming over the
 * triangulations of an edge's link, rings up to MaxRingSize tets) and, with
 * MultiFaceRemoval, his multi-face removal (2-3 flips and beyond). A change is
 * made only where the local minimum quality rises (by more than
 * MinimumImprovement). Boundary faces, faces between regions of RegionArray
 * and faces next to non-tet cells never change. The points are the input's,
 * same order, bit-identical; new tets take the cell data of the old tet that
 * contains their centroid. Field data reports the flips by kind and size and
 * the tets below each threshold before and after.
 */
#ifndef vtkReconnectDPFlips_h
#define vtkReconnectDPFlips_h

#include "LocalRemeshFiltersModule.h"
#include "vtkLocalRemeshProperties.h"
#include "vtkLocalRemeshStage.h"

#include <string>
#include <vector>

class LOCALREMESHFILTERS_EXPORT vtkReconnectDPFlips : public vtkLocalRemeshStage
{
public:
  static vtkReconnectDPFlips* New();
  vtkTypeMacro(vtkReconnectDPFlips, vtkLocalRemeshStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The quality the sweep raises, and the sweep (default thresholds 0.1 0.2 0.3 0.4).
  vtkLocalRemeshObjectiveProperty;
  vtkLocalRemeshReconnectionProperties;

  /// Also record every change made, in order, as field data arrays
  /// ChangeOperation (0 edge removal, 1 multi-face removal), ChangeSize (ring
  /// size m or face count k), ChangeQualityBefore and ChangeQualityAfter (the
  /// minimum objective of the cavity before and after; -1 for an inverted or flat
  /// tet): the paper's Fig. 10 data. Off by default.
  vtkSetMacro(RecordChanges, bool);
  vtkGetMacro(RecordChanges, bool);
  vtkBooleanMacro(RecordChanges, bool);

protected:
  vtkReconnectDPFlips();
  ~vtkReconnectDPFlips() override = default;
  bool RunPiece(vtkUnstructuredGrid* input, vtkUnstructuredGrid* output, bool seam) override;

  // (defaults: the core's, set in the constructor; zero until then)
  vtkLocalRemeshObjectiveMember;
  vtkLocalRemeshReconnectionMembers;
  bool RecordChanges = false;

private:
  vtkReconnectDPFlips(const vtkReconnectDPFlips&) = delete;
  void operator=(const vtkReconnectDPFlips&) = delete;
};

#endif
