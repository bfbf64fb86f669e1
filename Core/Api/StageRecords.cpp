#include "Api/StageRecords.h"

#include <algorithm>
#include <cassert>
#include <iterator>
#include <tuple>

namespace localremesh
{
namespace api
{
namespace
{
// Every stage's record, in the order of the user guide's sections, and how
// its values from the pieces of a partitioned mesh make the whole mesh's
// (Merge: one place for both facts).
constexpr RecordInfo kStageRecords[] = {
  { "DegenerateTypeCounts", Merge::Sum },
  { "ClassificationThresholds", Merge::First },
  { "ObjectiveBefore", Merge::ByComponent },
  { "ObjectiveAfter", Merge::ByComponent },
  { "TetsBelowThresholdBefore", Merge::Sum },
  { "TetsBelowThresholdAfter", Merge::Sum },
  { "PercentRemovedBelowThreshold", Merge::First }, // (recomputed from the counts)
  { "SweepThresholds", Merge::First },
  { "EdgeRemovalsByRingSize", Merge::Sum },
  { "FaceRemovalsByFaceCount", Merge::Sum },
  { "ReconnectSeconds", Merge::Maximum }, // (time: the slowest piece's)
  { "ChangeOperation", Merge::Concatenate }, // (RecordChanges' lists of changes)
  { "ChangeSize", Merge::Concatenate },
  { "ChangeQualityBefore", Merge::Concatenate },
  { "ChangeQualityAfter", Merge::Concatenate },
  { "DegenerateFound", Merge::Sum },
  { "DegenerateRepaired", Merge::Sum },
  { "DegenerateLeft", Merge::Sum },
  { "LeftNotTried", Merge::Sum },
  { "LeftNoRepairApplies", Merge::Sum },
  { "LeftLocked", Merge::Sum },
  { "LeftNotConforming", Merge::Sum },
  { "LeftWouldInvert", Merge::Sum },
  { "LeftWouldLowerQuality", Merge::Sum },
  { "LeftBoundedBySurface", Merge::Sum },
  { "RepairsByMethod", Merge::Sum },
  { "Untangled", Merge::Sum },
  { "InvertedLeft", Merge::Sum },
  { "Polished", Merge::Sum },
  { "NodeChanges", Merge::Sum },
  { "LargestNodeDisplacement", Merge::Maximum },
  { "ObjectiveMinimum", Merge::Minimum },
  { "InvertedTets", Merge::Sum },
  { "RemovalPasses", Merge::Sum },
  { "RemoveSeconds", Merge::Maximum },
  { "DeformSolver", Merge::First },
  { "DeformIterations", Merge::Maximum },
  { "DeformResidual", Merge::Maximum },
  { "DeformSeconds", Merge::Maximum },
  { "DeformPreconditioner", Merge::Sum },
  { "DeformStageSeconds", Merge::Maximum },
  { "MotionReach", Merge::Sum },
  { "RigidNodes", Merge::Sum },
  { "RelaxedNodes", Merge::Sum },
  { "Substeps", Merge::Sum },
  { "DegenerateTypeCountsBefore", Merge::Sum },
  { "DegenerateTypeCountsAfter", Merge::Sum },
  { "MinDihedralAngle", Merge::Minimum },
  { "LowQualityInterior", Merge::Sum },
  { "DegenerateInterior", Merge::Sum },
  { "SizeChanges", Merge::Sum },
  { "LocalRemeshIterations", Merge::Sum },
  { "StageSeconds", Merge::Maximum },
  { "InvariantsPassed", Merge::Sum },
  { "InvariantViolations", Merge::Sum },
  { "Volume", Merge::Sum },
  { "PieceSeams", Merge::Sum },
};
/// <measure>Statistics (one a quality measure): by component.
constexpr RecordInfo kStatistics = { "Statistics", Merge::ByComponent };
// What a removal did (a DegenerateRemovalReport's or LocalRemeshReport's
// counts): DegenerateFound, DegenerateRepaired, DegenerateLeft (Type I-IV),
// the reasons Left*, RepairsByMethod.
template <class RemovalReport>
void AddRemovalCounts(Summary& s, const RemovalReport& report)
{
  const RefusalCounts& leftBecause = report.LeftBecause;
  const RepairCounts& made = report.RepairsMade;
  auto byType = [](const TypeCounts& counts) {
    return std::vector<std::int64_t>(counts.begin() + TypeI, counts.begin() + TypeIV + 1);
  };
  AddCounts(s, "DegenerateFound", byType(report.Found));
  AddCounts(s, "DegenerateRepaired", byType(report.Repaired));
  AddCounts(s, "DegenerateLeft", byType(report.Left));
  // in the order of RepairRefusal
  const char* reasons[] = { "LeftNotTried", "LeftNoRepairApplies", "LeftLocked", "LeftNotConforming",
    "LeftWouldInvert", "LeftWouldLowerQuality", "LeftBoundedBySurface" };
  static_assert(std::size(reasons) == std::tuple_size<RefusalCounts::value_type>::value);
  for (std::size_t why = 0; why < std::size(reasons); ++why)
  {
    TypeCounts counts{};
    for (int type = TypeI; type <= TypeIV; ++type)
    {
      counts[type] = leftBecause[type][why];
    }
    AddCounts(s, reasons[why], byType(counts));
  }
  // Type I-IV's repairs, then moves, then insertions
  AddCounts(s, "RepairsByMethod",
    std::vector<std::int64_t>(made.begin() + int(EditKind::TypeI), made.begin() + int(EditKind::Insertion) + 1));
}

} // namespace

const RecordInfo* FindStageRecord(const std::string& name)
{
  const std::string seam = "Seam";
  if (name.size() > seam.size() && name.compare(0, seam.size(), seam) == 0)
  {
    return FindStageRecord(name.substr(seam.size()));
  }
  for (const auto& measure : kQualityMeasures)
  {
    if (name == std::string(measure.Name) + "Statistics")
    {
      return &kStatistics;
    }
  }
  const auto at = std::find_if(
    std::begin(kStageRecords), std::end(kStageRecords), [&name](const RecordInfo& r) { return name == r.Name; });
  return at == std::end(kStageRecords) ? nullptr : at;
}

bool IsStageRecord(const std::string& name)
{
  return FindStageRecord(name) != nullptr;
}

void AddTuple(Summary& s, const char* name, std::initializer_list<const char*> components,
  const std::vector<double>& values)
{
  assert(IsStageRecord(name) && values.size() == components.size());
  s.push_back({ name, std::vector<std::string>(components.begin(), components.end()), values, false });
}

void AddTypeCounts(Summary& s, const char* name, const CountsByType& counts)
{
  assert(IsStageRecord(name));
  SummaryEntry e{ name, {}, std::vector<double>(counts.begin(), counts.end()), true };
  for (int i = 0; i < kNumberOfDegenerateTypes; ++i)
  {
    e.Components.push_back(DegenerateTypeKey(NotATet + i));
  }
  s.push_back(std::move(e));
}

void AddCounts(Summary& s, const char* name, const std::vector<std::int64_t>& values)
{
  assert(IsStageRecord(name));
  s.push_back({ name, {}, std::vector<double>(values.begin(), values.end()), true });
}

Summary QualityRecords(const QualitySummary& whole, const ClassificationThresholds& t)
{
  Summary s;
  AddTypeCounts(s, "DegenerateTypeCounts", whole.Counts);
  for (int m = 0; m < kNumberOfQualityMeasures; ++m)
  {
    const auto& st = whole.Measures[m];
    const bool any = st.Count > 0;
    s.push_back({ std::string(kQualityMeasures[m].Name) + "Statistics", { "Minimum", "Mean", "Maximum", "Count" },
      { any ? st.Min : 0.0, st.Mean(), any ? st.Max : 0.0, static_cast<double>(st.Count) }, false });
  }
  AddTuple(s, "ClassificationThresholds", { "SE", "NE", "EAS", "EE" }, { t.SE, t.NE, t.EAS, t.EE });
  return s;
}

Summary ReconnectionRecords(const ReconnectionReport& report, const std::vector<double>& sweep, double seconds)
{
  Summary s;
  AddCounts(s, "EdgeRemovalsByRingSize", report.EdgeRemovals);
  AddCounts(s, "FaceRemovalsByFaceCount", report.FaceRemovals);
  AddCounts(s, "TetsBelowThresholdBefore", report.BelowBefore);
  AddCounts(s, "TetsBelowThresholdAfter", report.BelowAfter);
  SummaryEntry thresholds{ "SweepThresholds", {}, sweep, false }, removed{ "PercentRemovedBelowThreshold", {}, {}, false };
  for (std::size_t i = 0; i < sweep.size(); ++i)
  {
    const auto before = report.BelowBefore[i];
    removed.Values.push_back(before ? 100.0 * double(before - report.BelowAfter[i]) / double(before) : 0.0);
  }
  s.push_back(std::move(thresholds));
  s.push_back(std::move(removed));
  AddTuple(s, "ObjectiveBefore", { "Minimum", "Mean" }, { report.MinBefore, report.MeanBefore });
  AddTuple(s, "ObjectiveAfter", { "Minimum", "Mean" }, { report.MinAfter, report.MeanAfter });
  AddTuple(s, "InvertedTets", { "Before", "After" }, { double(report.InvertedBefore), double(report.InvertedAfter) });
  AddTuple(s, "NodeChanges", { "Moved", "Created", "Deleted" }, { 0.0, 0.0, 0.0 });
  AddTuple(s, "ReconnectSeconds", { "Seconds" }, { seconds });
  return s;
}

void AddUntangling(Summary& s, std::int64_t untangled, const TangledCounts& left, std::int64_t polished)
{
  AddTuple(s, "Untangled", { "Tets" }, { double(untangled) });
  AddTuple(s, "InvertedLeft", { "AllNodesLocked", "NoMoveFound" },
    { double(left[int(TangledReason::AllNodesLocked)]), double(left[int(TangledReason::NoMoveFound)]) });
  AddTuple(s, "Polished", { "Tets" }, { double(polished) });
}

static void AddNodeCounts(Summary& s, const NodeCounts& nodes)
{
  AddTuple(s, "NodeChanges", { "Moved", "Created", "Deleted" },
    { double(nodes.Moved), double(nodes.Created), double(nodes.Deleted) });
  AddTuple(s, "LargestNodeDisplacement", { "Distance" }, { nodes.LargestDisplacement });
}

Summary RemovalRecords(const DegenerateRemovalReport& report, const NodeCounts& nodes, double seconds)
{
  Summary s;
  AddRemovalCounts(s, report);
  AddNodeCounts(s, nodes);
  AddTuple(s, "ObjectiveMinimum", { "Before", "After" }, { report.MinBefore, report.MinAfter });
  AddTuple(s, "InvertedTets", { "Before", "After" }, { double(report.InvertedBefore), double(report.InvertedAfter) });
  AddUntangling(s, report.Untangled, report.TangledLeft, report.Polished);
  AddTuple(s, "RemovalPasses", { "Passes", "Reconnections" }, { double(report.Passes), double(report.Reconnections) });
  AddTuple(s, "RemoveSeconds", { "Seconds" }, { seconds });
  return s;
}

void AddMotion(Summary& s, const MeshMotionReport& motion, double seconds)
{
  const PseudoElasticReport& solve = motion.Solve;
  AddTuple(s, "DeformIterations", { "Iterations" }, { double(solve.Iterations) });
  AddTuple(s, "DeformResidual", { "RelativeResidual" }, { solve.Residual });
  AddTuple(s, "DeformSolver", { "Solver" }, { double(static_cast<int>(solve.Used)) });
  AddTuple(s, "DeformPreconditioner", { "Preconditioner" }, { double(static_cast<int>(solve.Preconditioner)) });
  AddTuple(s, "RigidNodes", { "Nodes" }, { double(motion.Layers.LayerNodes) });
  AddTuple(s, "RelaxedNodes", { "Candidates", "Moved" },
    { double(motion.Relaxation.Candidates), double(motion.Relaxation.Moved) });
  AddTuple(s, "MotionReach", { "Distance", "HeldNodes" }, { motion.Reach.Distance, double(motion.Reach.Held) });
  AddTuple(s, "DeformSeconds", { "Seconds" }, { seconds });
  AddTuple(s, "DeformStageSeconds",
    { "Graph", "RigidLayers", "Assembly", "Setup", "Solve", "Relaxation", "InversionChecks" },
    { motion.GraphSeconds, motion.LayersSeconds, solve.AssemblySeconds, solve.SetupSeconds, solve.SolveSeconds,
      motion.RelaxationSeconds, motion.CheckSeconds });
}

Summary RemeshRecords(const LocalRemeshReport& report, const NodeCounts& nodes, std::int64_t nonTets, double seconds)
{
  Summary s;
  auto typeCounts = [&](const char* name, const MeshSummary& m) {
    CountsByType counts = m.Types;
    counts[NotATet + 1] = nonTets; // (indexed by type + 1)
    AddTypeCounts(s, name, counts);
  };
  typeCounts("DegenerateTypeCountsBefore", report.Before);
  typeCounts("DegenerateTypeCountsAfter", report.After);
  AddTuple(s, "ObjectiveMinimum", { "Before", "After" }, { report.Before.MinObjective, report.After.MinObjective });
  AddTuple(s, "MinDihedralAngle", { "Before", "After" }, { report.Before.MinDihedral, report.After.MinDihedral });
  AddTuple(s, "LowQualityInterior", { "Before", "After" },
    { double(report.Before.LowQualityInterior), double(report.After.LowQualityInterior) });
  AddTuple(s, "DegenerateInterior", { "Before", "After" },
    { double(report.Before.DegenerateInterior), double(report.After.DegenerateInterior) });
  AddRemovalCounts(s, report);
  AddUntangling(s, report.Untangled, report.TangledLeft, report.Polished);
  const int inverted = Inverted + 1; // (Types' index)
  AddTuple(s, "InvertedTets", { "Before", "After" },
    { double(report.Before.Types[inverted]), double(report.After.Types[inverted]) });
  AddNodeCounts(s, nodes);
  AddTuple(s, "SizeChanges", { "Splits", "Collapses", "LongLeft", "ShortLeft" },
    { double(report.Size.Splits), double(report.Size.Collapses), double(report.Size.LongLeft),
      double(report.Size.ShortLeft) });
  AddTuple(s, "LocalRemeshIterations", { "Iterations", "Reconnections" },
    { double(report.Iterations), double(report.Reconnections) });
  AddTuple(s, "StageSeconds", { "Reconnect", "Remove", "Size", "Total" },
    { report.ReconnectSeconds, report.RemoveSeconds, report.SizeSeconds, seconds });
  return s;
}
} // namespace api
} // namespace localremesh
