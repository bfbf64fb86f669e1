// The filters' properties as the core's options and back (the constructors
// take their defaults from the core's), in one place for the properties
// several filters share (Reconnect's are Local Remesh's, Remove Degenerate
// Tets' too): templates over any filter with those getters and setters.
#ifndef vtkLocalRemeshOptions_h
#define vtkLocalRemeshOptions_h

#include "vtkLocalRemeshConversion.h"

#include "Reconnect/Reconnection.h"
#include "Repair/DegenerateRemoval.h"

#include "vtkAlgorithm.h"

namespace vtkLocalRemeshOptions
{
/// How a filter's stage runs: the SMP backend's loop and width, and the
/// filter's progress.
inline localremesh::StageContext Context(vtkAlgorithm* f)
{
  localremesh::StageContext context;
  context.ParallelFor = vtkLocalRemeshConversion::SMPParallelFor();
  context.ParallelWidth = vtkLocalRemeshConversion::SMPParallelWidth();
  context.Progress = vtkLocalRemeshConversion::ProgressCallback(f);
  return context;
}

/// Objective, ThresholdSweep, MaxRingSize, MultiFaceRemoval, MinimumImprovement.
template <typename Filter>
localremesh::ReconnectionOptions Reconnection(Filter* f)
{
  localremesh::ReconnectionOptions o;
  o.Quality = vtkLocalRemeshConversion::ObjectiveOf(f->GetObjective());
  o.MaxRingSize = f->GetMaxRingSize();
  o.MultiFaceRemoval = f->GetMultiFaceRemoval();
  o.ThresholdSweep.clear();
  for (int i = 0; i < f->GetNumberOfSweepThresholds(); ++i)
  {
    o.ThresholdSweep.push_back(f->GetSweepThreshold(i));
  }
  o.MinimumImprovement = f->GetMinimumImprovement();
  return o;
}

/// The inverse: the reconnection properties set to `o`'s values.
template <typename Filter>
void SetReconnectionProperties(Filter* f, const localremesh::ReconnectionOptions& o)
{
  f->SetObjective(int(o.Quality));
  f->ClearSweepThresholds();
  for (const double threshold : o.ThresholdSweep)
  {
    f->AddSweepThreshold(threshold);
  }
  f->SetMaxRingSize(o.MaxRingSize);
  f->SetMultiFaceRemoval(o.MultiFaceRemoval);
  f->SetMinimumImprovement(o.MinimumImprovement);
}

/// The four thresholds, Objective, TypeIBreakPoint, TryAllRepairs, MaxPasses,
/// PolishBelow, FlipPlanarBoundary, ReconnectBetweenPasses, ReconnectEachRepair; the reconnection between
/// passes: `reconnection`'s settings when given.
template <typename Filter>
localremesh::DegenerateRemovalOptions Removal(
  Filter* f, const localremesh::ReconnectionOptions* reconnection = nullptr)
{
  localremesh::DegenerateRemovalOptions o;
  o.Thresholds = { f->GetSEThreshold(), f->GetNEThreshold(), f->GetEASThreshold(), f->GetEEThreshold() };
  o.Quality = vtkLocalRemeshConversion::ObjectiveOf(f->GetObjective());
  o.TypeIBreakPoint = static_cast<localremesh::BreakPoint>(f->GetTypeIBreakPoint());
  o.TryAllRepairs = f->GetTryAllRepairs();
  o.MaxPasses = f->GetMaxPasses();
  o.PolishBelow = f->GetPolishBelow();
  o.FlipPlanarBoundary = f->GetFlipPlanarBoundary();
  o.ReconnectBetweenPasses = f->GetReconnectBetweenPasses();
  o.ReconnectEachRepair = f->GetReconnectEachRepair();
  if (reconnection)
  {
    o.Reconnection = *reconnection;
  }
  return o;
}

/// The inverse: the removal properties set to `o`'s values.
template <typename Filter>
void SetRemovalProperties(Filter* f, const localremesh::DegenerateRemovalOptions& o)
{
  f->SetSEThreshold(o.Thresholds.SE);
  f->SetNEThreshold(o.Thresholds.NE);
  f->SetEASThreshold(o.Thresholds.EAS);
  f->SetEEThreshold(o.Thresholds.EE);
  f->SetObjective(int(o.Quality));
  f->SetTypeIBreakPoint(int(o.TypeIBreakPoint));
  f->SetTryAllRepairs(o.TryAllRepairs);
  f->SetMaxPasses(o.MaxPasses);
  f->SetPolishBelow(o.PolishBelow);
  f->SetFlipPlanarBoundary(o.FlipPlanarBoundary);
  f->SetReconnectBetweenPasses(o.ReconnectBetweenPasses);
  f->SetReconnectEachRepair(o.ReconnectEachRepair);
}
}

#endif
