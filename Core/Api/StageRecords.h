// What a stage says about its run: named records with named components, one
// source for both the ParaView filters' field data (vtkLocalRemeshFieldData
// writes each record as an array) and the API's summary (Api/Stages.h).
#pragma once

#include "Motion/MeshMotion.h"
#include "Quality/QualitySummary.h"
#include "Reconnect/Reconnection.h"
#include "Remesh/LocalRemesh.h"
#include "Repair/DegenerateRemoval.h"

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

/// The core is built with hidden symbols (Core/CMakeLists.txt); what a
/// caller of the installed library links to is marked with this.
#define LOCALREMESH_API __attribute__((visibility("default")))

namespace localremesh
{
namespace api
{
/// One record: a tuple of named components (e.g. "MinDihedralAngle" {"Before",
/// "After"}), or a list of counts, one per tuple, with no component names.
struct SummaryEntry
{
  std::string Name;
  std::vector<std::string> Components; ///< empty: a list
  std::vector<double> Values;
  bool Integral = false; ///< counts (field data: vtkIdTypeArray), else doubles
};
using Summary = std::vector<SummaryEntry>;

/// How a record's values on the pieces of a partitioned mesh make the whole
/// mesh's: summed, the least, the largest, the cell-weighted mean, the first
/// piece's, the pieces' lists one after the other; ByComponent: by its
/// components' names (Minimum, Maximum and Mean as said, any other summed).
enum class Merge
{
  Sum,
  Minimum,
  Maximum,
  Mean,
  First,
  Concatenate,
  ByComponent
};
struct RecordInfo
{
  const char* Name;
  Merge AcrossPieces;
};
/// The record `name` (a seam phase's, "Seam" + name, too), or null for an
/// array no stage writes.
LOCALREMESH_API const RecordInfo* FindStageRecord(const std::string& name);
/// Whether `name` is a record one of the stages writes about its own output
/// (so a stage downstream drops it: it describes a mesh that stage changed).
LOCALREMESH_API bool IsStageRecord(const std::string& name);

void AddTuple(Summary& s, const char* name, std::initializer_list<const char*> components,
  const std::vector<double>& values);
/// The counts of tets by DegenerateType, components by DegenerateTypeKey.
void AddTypeCounts(Summary& s, const char* name, const CountsByType& counts);
void AddCounts(Summary& s, const char* name, const std::vector<std::int64_t>& values);

/// Compute EE/NE Quality's: DegenerateTypeCounts, <measure>Statistics, ClassificationThresholds.
Summary QualityRecords(const QualitySummary& whole, const ClassificationThresholds& thresholds);
/// Reconnect's: the changes by size, the paper's Fig. 9 counts per threshold of
/// `sweep`, the objective and inverted tets before and after, the seconds.
Summary ReconnectionRecords(const ReconnectionReport& report, const std::vector<double>& sweep, double seconds);
/// Untangled, InvertedLeft (AllNodesLocked, NoMoveFound) and Polished (the
/// tets lifted below PolishBelow: the removal's work beyond its types).
void AddUntangling(Summary& s, std::int64_t untangled, const TangledCounts& left, std::int64_t polished);

/// How an edit changed the nodes (the output's writer counts them).
struct NodeCounts
{
  std::int64_t Moved = 0, Created = 0, Deleted = 0;
  double LargestDisplacement = 0.0; ///< of a moved input node
};
/// Remove Degenerate Tets'.
Summary RemovalRecords(const DegenerateRemovalReport& report, const NodeCounts& nodes, double seconds);
/// A pseudo-elastic motion's: DeformIterations, DeformResidual, DeformSolver,
/// DeformPreconditioner, RigidNodes, RelaxedNodes, MotionReach, DeformSeconds
/// and DeformStageSeconds. (Deform adds InvertedTets.)
void AddMotion(Summary& s, const MeshMotionReport& motion, double seconds);
/// Local Remesh's (`nonTets`: cells passed through, counted as NotATet).
Summary RemeshRecords(const LocalRemeshReport& report, const NodeCounts& nodes, std::int64_t nonTets, double seconds);
} // namespace api
} // namespace localremesh
