// Small helpers that record what a stage did as field data arrays.
#ifndef vtkLocalRemeshFieldData_h
#define vtkLocalRemeshFieldData_h

#include "Api/StageRecords.h"
#include "Motion/MeshMotion.h"

#include <cstdint>
#include <string>
#include <initializer_list>
#include <vector>

class vtkAlgorithm;
class vtkFieldData;
class vtkMultiProcessController;

namespace vtkLocalRemeshFieldData
{
/// Every record of a stage's summary as a field array (Integral ones as
/// vtkIdTypeArray, lists as one value per tuple).
void AddSummary(vtkFieldData* fd, const localremesh::api::Summary& summary);
/// One tuple with named components, e.g. ("Volume", {"Before", "After"}, {v0, v1}).
void AddTuple(vtkFieldData* fd, const char* name, std::initializer_list<const char*> components,
  const std::vector<double>& values);
/// Whether `name` is a field array one of the stages writes about its own
/// output (the figures of its run: counts, minima, seconds, its changes, the
/// Seam* of its second phase). Every writer here asserts it of its arrays.
bool IsStageRecord(const std::string& name);
/// The output's field data from the input's: every array but the stage
/// records of the stages upstream, which describe a mesh this stage changed
/// (the stage writes its own after).
void CarryUpstream(vtkFieldData* input, vtkFieldData* output);

/// The records of a pseudo-elastic motion: DeformIterations, DeformResidual,
/// DeformSolver, DeformPreconditioner, RigidNodes, RelaxedNodes, MotionReach, DeformSeconds
/// (all of it, `seconds`) and DeformStageSeconds (its parts). Deform adds InvertedTets.
void AddMotion(vtkFieldData* fd, const localremesh::MeshMotionReport& motion, double seconds);
/// The warning to give when the field data counts degenerate tets left
/// (DegenerateLeft) or tets that are not positive (InvertedTets' After, or
/// DegenerateTypeCountsAfter's Inverted); empty when there are none.
std::string LeftWarning(vtkFieldData* fd);
/// That warning from `filter`, once for the whole mesh (on rank 0 under MPI).
void WarnWhatIsLeft(vtkAlgorithm* filter, vtkFieldData* fd, vtkMultiProcessController* controller);

/// The pieces' field data (the arrays their stage wrote) as the whole mesh's,
/// each component by its meaning: counts summed, minima and maxima (times:
/// the slowest piece), means weighted by their Count component or by the
/// pieces' `cells`, thresholds as they are, lists of changes concatenated.
void Reduce(const std::vector<vtkFieldData*>& pieces, const std::vector<double>& cells, vtkFieldData* whole);
/// Adds the arrays of the seam layer's run (see vtkLocalRemeshSeams) as
/// Seam*, and to the counts of the state after (DegenerateLeft,
/// DegenerateTypeCountsAfter, TetsBelowThresholdAfter, InvertedTets' After)
/// what the layer's run changed of them.
void AddSeamLayer(vtkFieldData* whole, vtkFieldData* layer);
}

#endif
