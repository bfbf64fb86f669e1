#include "Api/Stages.h"

#include "Api/ArrayConversion.h"
#include "Api/InputProblems.h"
#include "Api/ThreadLoop.h"
#include "Base/ThreadScratch.h"
#include "Mesh/MeshLocks.h"
#include "Quality/QualitySummary.h"
#include "Reconnect/SweepMemory.h"
#include "Repair/SurfaceBound.h"
#include "Size/TargetSize.h"

#include <chrono>
#include <cmath>
#include <numeric>

// Each stage here is its filter's RunPiece (Filters/vtk*.cxx) for a mesh of
// tets on one process: the same checks, options, core calls and output.
namespace localremesh
{
namespace api
{
namespace
{
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool IsNone(const std::string& name)
{
  return name.empty() || name == "(none)";
}

/// A stage's context on `threads`.
StageContext OnThreads(const Threads& threads)
{
  StageContext context;
  context.ParallelFor = ThreadLoop(threads.Count);
  context.ParallelWidth = ThreadCount(threads.Count);
  return context;
}

/// The input's sweep memory per slot (empty without one).
std::vector<std::uint64_t> SweepMemoryOf(const ArrayMesh& mesh)
{
  return mesh.SweepMemory.size() == mesh.Tets.size() ? mesh.SweepMemory : std::vector<std::uint64_t>();
}

/// The output's records: the stage's own, none of an upstream stage's.
void Record(ArrayMesh& out, Summary summary)
{
  out.Report = std::move(summary);
}

/// The displacement array's values per node; throws InputError for a missing,
/// malformed or (at a prescribed node) non-finite one.
void ReadPrescribedMotion(const ArrayMesh& input, const TrackedMesh& in, const std::string& name,
  std::vector<char>& prescribed, std::vector<Vec3>& displacement)
{
  const DataArray* array = input.FindPointArray(name);
  if (!array)
  {
    throw InputError(NoDisplacementArrayProblem(name));
  }
  const std::string components = DisplacementComponentsProblem(name, array->Components);
  if (!components.empty())
  {
    throw InputError(components);
  }
  const TetMesh& mesh = in.Mesh;
  prescribed = PrescribedNodes(mesh, ComputeLocks(mesh, in.Regions, FaceSet()));
  std::vector<char> used(mesh.NumberOfPoints(), 0);
  for (const auto& t : input.Tets)
  {
    for (std::int64_t v : t)
    {
      used[v] = 1;
    }
  }
  displacement.resize(mesh.NumberOfPoints());
  for (std::size_t v = 0; v < displacement.size(); ++v)
  {
    displacement[v] = { array->Values[3 * v], array->Values[3 * v + 1], array->Values[3 * v + 2] };
  }
  const std::string values = CheckDisplacements(name, prescribed, used, displacement);
  if (!values.empty())
  {
    throw InputError(values);
  }
}

/// The target edge length of every node: the named point array, or the mesh's own.
std::vector<double> TargetSizes(const ArrayMesh& input, const std::string& name, const TetMesh& mesh)
{
  if (IsNone(name))
  {
    return MeshSizes(mesh);
  }
  const DataArray* array = input.FindPointArray(name);
  if (!array || array->Components != 1)
  {
    throw InputError(SizeArrayProblem(name));
  }
  std::vector<double> size(array->Values.begin(), array->Values.begin() + mesh.NumberOfPoints());
  const std::string problem = CheckTargetSizes(name, mesh, size);
  if (!problem.empty())
  {
    throw InputError(problem);
  }
  return size;
}

/// The cell array kSurfaceBoundArray of `out` (`coreNodes`: WriteEdited's, or
/// empty for an unchanged mesh).
void WriteSurfaceBounds(const std::vector<BoundedTet>& bounded, const std::vector<Index>& coreNodes, ArrayMesh& out)
{
  auto nodesOf = [&](std::size_t c) {
    const std::array<std::int64_t, 4>& t = out.Tets[c];
    return Tet{ Index(t[0]), Index(t[1]), Index(t[2]), Index(t[3]) };
  };
  out.SetCellArray({ kSurfaceBoundArray, 1, false, SurfaceBoundsOfCells(bounded, out.Tets.size(), nodesOf, coreNodes) });
}
} // namespace

ArrayMesh ComputeQuality(const ArrayMesh& mesh, const ClassificationThresholds& thresholds)
{
  ToCore(mesh, std::string(), false); // (the points' and ids' checks)
  ArrayMesh out = mesh;
  const std::size_t cells = mesh.Tets.size();
  DataArray measures[kNumberOfQualityMeasures];
  for (int m = 0; m < kNumberOfQualityMeasures; ++m)
  {
    measures[m] = { kQualityMeasures[m].Name, 1, false, std::vector<double>(cells) };
  }
  DataArray types{ "DegenerateType", 1, true, std::vector<double>(cells) };
  DataArray projects{ "NFReal", 1, true, std::vector<double>(cells) };
  DataArray crossing{ "EECrossing", 1, true, std::vector<double>(cells) };
  QualitySummary whole;
  for (std::size_t c = 0; c < cells; ++c)
  {
    const auto& t = mesh.Tets[c];
    const Vec3 p[4] = { mesh.Points[t[0]], mesh.Points[t[1]], mesh.Points[t[2]], mesh.Points[t[3]] };
    const TetRating rating = RateTet(p, thresholds);
    for (int m = 0; m < kNumberOfQualityMeasures; ++m)
    {
      measures[m].Values[c] = rating.Quality.*kQualityMeasures[m].Field;
    }
    types.Values[c] = rating.Type;
    projects.Values[c] = rating.Quality.NFDetail.ProjectsInside ? 1 : 0;
    crossing.Values[c] = rating.Quality.EEDetail.Crossing ? 1 : 0;
    whole.Add(rating);
  }
  for (DataArray& a : measures)
  {
    out.SetCellArray(std::move(a));
  }
  out.SetCellArray(std::move(projects));
  out.SetCellArray(std::move(crossing));
  out.SetCellArray(std::move(types));
  Record(out, QualityRecords(whole, thresholds));
  return out;
}

ArrayMesh Reconnect(const ArrayMesh& mesh, const ReconnectOptions& options)
{
  const ScratchRun scratch;
  const auto start = Clock::now();
  if (mesh.Tets.empty())
  {
    return mesh;
  }
  TrackedMesh in = ToCore(mesh, options.RegionArray, false);
  ReconnectionOptions o = options.Reconnection;
  StageContext context = OnThreads(options.Parallel);
  std::vector<std::uint64_t> memory = SweepMemoryOf(mesh);
  context.SweepMemory = &memory;
  ReconnectionReport report;
  ArrayMesh out;
  if (NothingToGain(in, o, context, report))
  {
    out = mesh; // every tet that could gain was looked at before, and nothing near it changed since
  }
  else
  {
    BuildAdjacency(in);
    report = localremesh::Reconnect(in, o, context);
    out.Points = mesh.Points; // not one node moves
    out.PointData = mesh.PointData;
    WriteSweepMemory(memory, WriteTets(mesh, in, nullptr, out), out);
  }
  Record(out, ReconnectionRecords(report, o.ThresholdSweep, SecondsSince(start)));
  return out;
}

ArrayMesh RemoveDegenerateTets(const ArrayMesh& mesh, const RemoveOptions& options)
{
  const ScratchRun scratch;
  const auto start = Clock::now();
  if (mesh.Tets.empty())
  {
    return mesh;
  }
  TrackedMesh in = ToCore(mesh, options.RegionArray);
  DegenerateRemovalOptions o = options.Removal;
  StageContext context = OnThreads(options.Parallel);
  // the reconnection passes keep the sweep's memory up to date around the repairs
  std::vector<std::uint64_t> memory = SweepMemoryOf(mesh);
  context.SweepMemory = &memory;
  DegenerateRemovalReport report;
  NodeCounts nodes;
  ArrayMesh out;
  std::vector<Index> coreNodes;
  if (HasTetsToRepair(in.Mesh, o, context, report))
  {
    report = localremesh::RemoveDegenerateTets(in, o, context);
    out = WriteEdited(mesh, in, nodes, &coreNodes, &memory);
  }
  else
  {
    out = WriteUnchanged(mesh); // nothing to repair (a loop's steady state)
  }
  WriteSurfaceBounds(report.BoundedLeft, coreNodes, out);
  Record(out, RemovalRecords(report, nodes, SecondsSince(start)));
  return out;
}

ArrayMesh PseudoElasticDeform(const ArrayMesh& mesh, const DeformOptions& options)
{
  const ScratchRun scratch;
  const auto start = Clock::now();
  if (mesh.Tets.empty())
  {
    return mesh;
  }
  if (!mesh.FindPointArray(options.Displacement))
  {
    throw InputError(NoDisplacementArrayProblem(options.Displacement));
  }
  const TrackedMesh in = ToCore(mesh, options.RegionArray);
  std::vector<char> prescribed;
  std::vector<Vec3> displacement;
  ReadPrescribedMotion(mesh, in, options.Displacement, prescribed, displacement);
  const MeshMotionReport report = MoveMesh(in.Mesh, prescribed, displacement, options.Motion, OnThreads(options.Parallel));
  if (!report.Solve.Converged)
  {
    throw std::runtime_error("The pseudo-elastic solve failed: " + report.Solve.Error);
  }
  ArrayMesh out = mesh;
  DataArray moved{ "MeshDisplacement", 3, false, std::vector<double>(3 * mesh.Points.size()) };
  for (Index v = 0; v < in.Mesh.NumberOfPoints(); ++v)
  {
    out.Points[v] = MovedPoint(in.Mesh, displacement, v);
    std::copy(displacement[v].begin(), displacement[v].end(), moved.Values.begin() + 3 * std::size_t(v));
  }
  out.SetPointArray(std::move(moved));
  Summary s;
  AddMotion(s, report, SecondsSince(start));
  AddTuple(s, "InvertedTets", { "Before", "After" }, { double(report.InvertedBefore), double(report.InvertedAfter) });
  Record(out, std::move(s));
  return out;
}

ArrayMesh LocalRemesh(const ArrayMesh& mesh, const RemeshOptions& options)
{
  const ScratchRun scratch;
  const auto start = Clock::now();
  if (mesh.Tets.empty())
  {
    return mesh;
  }
  const LocalRemeshOptions& remesh = options.Remesh;
  const std::string band = SizeBandProblem(remesh.Size.SplitAbove, remesh.Size.CollapseBelow);
  if (!band.empty())
  {
    throw InputError(band);
  }
  TrackedMesh in = ToCore(mesh, options.RegionArray);
  const DataArray* carried = mesh.FindPointArray(kTargetSizeArray);
  const bool useCarried = IsNone(options.SizeArray) && !options.SizeFromMesh && carried && carried->Components == 1;
  std::vector<double> size = TargetSizes(mesh, useCarried ? kTargetSizeArray : options.SizeArray, in.Mesh);

  LocalRemeshOptions o = remesh;
  o.Removal.Reconnection = o.Reconnection; // between passes: the same reconnection
  const StageContext context = OnThreads(options.Parallel);
  const bool moving = !IsNone(options.DisplacementArray);
  MoveAndRemeshReport step; // (without the motion, only its Remesh)
  if (moving)
  {
    std::vector<char> prescribed;
    std::vector<Vec3> displacement;
    ReadPrescribedMotion(mesh, in, options.DisplacementArray, prescribed, displacement);
    MoveAndRemeshOptions motion = options.Motion;
    motion.Remesh = o;
    step = MoveAndRemesh(in, size, { prescribed, displacement }, motion, context);
    if (!step.Motion.Solve.Converged && !step.Motion.Solve.Aborted)
    {
      throw std::runtime_error(
        "The pseudo-elastic solve of part " + std::to_string(step.Substeps + 1) + " failed: " + step.Motion.Solve.Error);
    }
  }
  else
  {
    step.Remesh = RunLocalRemesh(in, size, o, context);
  }
  const LocalRemeshReport& report = step.Remesh;
  std::vector<Index> coreNodes;
  NodeCounts nodes;
  ArrayMesh out = WriteEdited(mesh, in, nodes, &coreNodes);
  DataArray target{ kTargetSizeArray, 1, false, std::vector<double>(coreNodes.size()) };
  for (std::size_t i = 0; i < coreNodes.size(); ++i)
  {
    target.Values[i] = size[coreNodes[i]];
  }
  out.SetPointArray(std::move(target)); // the input's, carried: ours replaces it
  WriteSurfaceBounds(report.BoundedLeft, coreNodes, out);
  Summary s = RemeshRecords(report, nodes, 0, SecondsSince(start));
  if (moving)
  {
    AddMotion(s, step.Motion, step.MotionSeconds);
    AddTuple(s, "Substeps", { "Parts", "InvertedByMotion" }, { double(step.Substeps), double(step.InvertedByMotion) });
  }
  Record(out, std::move(s));
  return out;
}
InvariantCheck CheckInvariants(const ArrayMesh& before, const ArrayMesh& after, const InvariantOptions& options)
{
  const ScratchRun scratch;
  const TrackedMesh in = ToCore(before, options.RegionArray); // (bad input: the original cannot be checked)
  InvariantCheck check;
  try
  {
    const TrackedMesh out = ToCore(after, options.RegionArray);
    std::vector<Index> original;
    if (const DataArray* ids = options.OriginalPointIdArray.empty() ? nullptr : after.FindPointArray(options.OriginalPointIdArray))
    {
      for (std::size_t i = 0; i < after.Points.size(); ++i)
      {
        original.push_back(static_cast<Index>(ids->Values[i * ids->Components]));
      }
    }
    check.Report = localremesh::CheckInvariants({ &in.Mesh, in.Regions, FaceSet() },
      { &out.Mesh, out.Regions, FaceSet() }, original,
      { options.AllowMovedNodes, options.VolumeTolerance, options.PlanarPatchesMayChange });
    check.Violations = check.Report.Violations;
  }
  catch (const InputError& e)
  {
    check.Violations.push_back(std::string("result: ") + e.what());
  }
  for (const DataArray& a : before.PointData)
  {
    if (!after.FindPointArray(a.Name))
    {
      check.Violations.push_back("point array '" + a.Name + "' is missing");
    }
  }
  for (const DataArray& a : before.CellData)
  {
    if (!after.FindCellArray(a.Name))
    {
      check.Violations.push_back("cell array '" + a.Name + "' is missing");
    }
  }
  return check;
}
} // namespace api
} // namespace localremesh
