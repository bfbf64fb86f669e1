// What every stage receives besides its mesh and its options (issue 25): how to
// run in parallel, how to report progress, and what it may keep between runs
// on the same mesh. The options say what a stage does; the context how it runs.
#pragma once

#include "Base/ParallelFor.h"
#include "Mesh/TetScoreCache.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace localremesh
{
struct SizeMemory;   // Size/EdgeSizing.h
struct RepairMemory; // Repair/CavityMemory.h

struct StageContext
{
  /// Runs body(begin, end) over [0, n), possibly in parallel (the VTK filters
  /// pass vtkSMPTools::For); unset: one call. No result depends on it.
  ParallelForFunction ParallelFor;
  /// How many bodies ParallelFor runs at once (the VTK filters: vtkSMPTools'
  /// threads): the repairs' last resorts try that many at a time.
  int ParallelWidth = 1;
  /// Called now and then with the fraction done; returning false aborts (the
  /// mesh stays valid, with the changes made so far).
  std::function<bool(double)> Progress;
  /// The tets' objective and types as far as known from an earlier pass over
  /// the same mesh, kept up to date (optional; ignored when it is for another
  /// mesh, objective or thresholds).
  TetScoreCache* Scores = nullptr;
  /// The reconnection sweep's memory between runs (Reconnect/SweepMemory.h;
  /// optional): in and out, per slot.
  std::vector<std::uint64_t>* SweepMemory = nullptr;
  /// The size control's memory between sweeps and runs (optional).
  SizeMemory* Sizing = nullptr;
  /// The removal's memory of its plans between runs on one tracked mesh
  /// (optional; only while every change goes through TrackedMesh::Apply).
  RepairMemory* Repairs = nullptr;

  /// Reports `fraction`; false when the caller aborts.
  bool Continue(double fraction) const { return !this->Progress || this->Progress(fraction); }
  /// The same context for a part of the work: its progress from `from` to
  /// `to` of this one's.
  StageContext Part(double from, double to) const
  {
    StageContext part = *this;
    if (this->Progress)
    {
      part.Progress = [progress = this->Progress, from, to](double f) { return progress(from + f * (to - from)); };
    }
    return part;
  }
  /// The same context without progress (for passes inside a stage's own).
  StageContext Quiet() const
  {
    StageContext quiet = *this;
    quiet.Progress = nullptr;
    return quiet;
  }
  /// Only the parallel hooks: for work that reports no progress and keeps no
  /// scores or memory of its own mesh.
  StageContext ParallelOnly() const
  {
    StageContext only;
    only.ParallelFor = this->ParallelFor;
    only.ParallelWidth = this->ParallelWidth;
    return only;
  }
};

/// A stage's options together with its context, for the functions that need
/// both (the pseudo-elastic solve's steps, the relaxation).
template <class O>
struct StageRun
{
  const O& Options;
  const StageContext& Context;
};
} // namespace localremesh
