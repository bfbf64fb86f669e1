// The properties several filters share, declared once (issue 25): for each
// group a macro of its accessors (in the public part) and one of its members
// (in the protected part), and its PrintSelf lines. The setters' clamps are
// the ranges of the server-manager XML's domains (Cxx.PropertyDefaults); the
// defaults are the core's, set in each constructor (vtkLocalRemeshOptions.h).
#ifndef vtkLocalRemeshProperties_h
#define vtkLocalRemeshProperties_h

#include "vtkIndent.h"

#include <ostream>
#include <vector>

/// The classification thresholds (§3.2), as fractions of a tet's mean edge
/// length (EAS is dimensionless).
#define vtkLocalRemeshThresholdProperties                                                                              \
  vtkSetClampMacro(SEThreshold, double, 0.0, 1.0);                                                                     \
  vtkGetMacro(SEThreshold, double);                                                                                    \
  vtkSetClampMacro(NEThreshold, double, 0.0, 1.0);                                                                     \
  vtkGetMacro(NEThreshold, double);                                                                                    \
  vtkSetClampMacro(EASThreshold, double, 0.0, 1.0);                                                                    \
  vtkGetMacro(EASThreshold, double);                                                                                   \
  vtkSetClampMacro(EEThreshold, double, 0.0, 1.0);                                                                     \
  vtkGetMacro(EEThreshold, double)
#define vtkLocalRemeshThresholdMembers double SEThreshold{}, NEThreshold{}, EASThreshold{}, EEThreshold{}

/// The quality the stage raises (0 EAS, 1 SF, 2 NSR, 3 min sine).
#define vtkLocalRemeshObjectiveProperty                                                                                \
  vtkSetClampMacro(Objective, int, 0, 3);                                                                              \
  vtkGetMacro(Objective, int)
#define vtkLocalRemeshObjectiveMember int Objective{}

/// Reconnection: the rising thresholds of the sweep (§3.1), the largest edge
/// ring, multi-face removal, the least rise a change must make.
#define vtkLocalRemeshReconnectionProperties                                                                           \
  void AddSweepThreshold(double value)                                                                                 \
  {                                                                                                                    \
    this->Sweep.push_back(value);                                                                                      \
    this->Modified();                                                                                                  \
  }                                                                                                                    \
  void ClearSweepThresholds()                                                                                          \
  {                                                                                                                    \
    if (!this->Sweep.empty())                                                                                          \
    {                                                                                                                  \
      this->Sweep.clear();                                                                                             \
      this->Modified();                                                                                                \
    }                                                                                                                  \
  }                                                                                                                    \
  int GetNumberOfSweepThresholds() const { return static_cast<int>(this->Sweep.size()); }                            \
  double GetSweepThreshold(int i) const { return this->Sweep[i]; }                                                     \
  vtkSetClampMacro(MaxRingSize, int, 3, 20);                                                                           \
  vtkGetMacro(MaxRingSize, int);                                                                                       \
  vtkSetMacro(MultiFaceRemoval, bool);                                                                                 \
  vtkGetMacro(MultiFaceRemoval, bool);                                                                                 \
  vtkBooleanMacro(MultiFaceRemoval, bool);                                                                             \
  vtkSetClampMacro(MinimumImprovement, double, 0.0, 1.0);                                                              \
  vtkGetMacro(MinimumImprovement, double)
#define vtkLocalRemeshReconnectionMembers                                                                              \
  std::vector<double> Sweep;                                                                                           \
  int MaxRingSize{};                                                                                                   \
  bool MultiFaceRemoval{};                                                                                             \
  double MinimumImprovement{}

/// Degenerate removal (§2.3): Type I's break point (0 midpoint, 1 nearest),
/// the best of all repairs or the first that works, the passes, and beyond the
/// paper: polishing below PolishBelow (0: off), flips of planar boundary
/// patches (off), the reconnection between passes and of each repair's
/// neighbourhood (on a copy, when no repair raises its cavity's minimum alone).
#define vtkLocalRemeshRemovalProperties                                                                                \
  vtkSetClampMacro(TypeIBreakPoint, int, 0, 1);                                                                        \
  vtkGetMacro(TypeIBreakPoint, int);                                                                                   \
  vtkSetMacro(TryAllRepairs, bool);                                                                                    \
  vtkGetMacro(TryAllRepairs, bool);                                                                                    \
  vtkBooleanMacro(TryAllRepairs, bool);                                                                                \
  vtkSetClampMacro(MaxPasses, int, 1, 100);                                                                            \
  vtkGetMacro(MaxPasses, int);                                                                                         \
  vtkSetClampMacro(PolishBelow, double, 0.0, 1.0);                                                                     \
  vtkGetMacro(PolishBelow, double);                                                                                    \
  vtkSetMacro(FlipPlanarBoundary, bool);                                                                               \
  vtkGetMacro(FlipPlanarBoundary, bool);                                                                               \
  vtkSetMacro(ReconnectBetweenPasses, bool);                                                                           \
  vtkGetMacro(ReconnectBetweenPasses, bool);                                                                           \
  vtkBooleanMacro(ReconnectBetweenPasses, bool);                                                                       \
  vtkSetMacro(ReconnectEachRepair, bool);                                                                              \
  vtkGetMacro(ReconnectEachRepair, bool);                                                                              \
  vtkBooleanMacro(ReconnectEachRepair, bool)
#define vtkLocalRemeshRemovalMembers                                                                                   \
  int TypeIBreakPoint{};                                                                                               \
  bool TryAllRepairs{};                                                                                                \
  int MaxPasses{};                                                                                                     \
  double PolishBelow{};                                                                                                \
  bool FlipPlanarBoundary{};                                                                                           \
  bool ReconnectBetweenPasses{};                                                                                       \
  bool ReconnectEachRepair{}

/// The pseudo-elastic motion (§2.4): element layers that move with each
/// moving boundary (0: none); beyond the paper, the relaxation after the solve
/// of the free nodes at tets the motion lowered below RelaxBelow's EAS (0:
/// off), and the solve's reach in times the moving boundary's extent (0: the
/// whole domain; Motion/MotionReach.h).
#define vtkLocalRemeshMotionProperties                                                                                 \
  vtkSetClampMacro(RigidLayers, int, 0, 20);                                                                           \
  vtkGetMacro(RigidLayers, int);                                                                                       \
  vtkSetClampMacro(RelaxBelow, double, 0.0, 1.0);                                                                      \
  vtkGetMacro(RelaxBelow, double);                                                                                     \
  vtkSetClampMacro(MotionReach, double, 0.0, 10.0);                                                                    \
  vtkGetMacro(MotionReach, double)
#define vtkLocalRemeshMotionMembers                                                                                    \
  int RigidLayers{};                                                                                                   \
  double RelaxBelow{};                                                                                                 \
  double MotionReach{}

namespace vtkLocalRemeshProperties
{
template <typename Filter>
void PrintThresholds(std::ostream& os, vtkIndent indent, Filter* f)
{
  os << indent << "Thresholds SE/NE/EAS/EE: " << f->GetSEThreshold() << " " << f->GetNEThreshold() << " "
     << f->GetEASThreshold() << " " << f->GetEEThreshold() << "\n";
}

template <typename Filter>
void PrintReconnection(std::ostream& os, vtkIndent indent, Filter* f)
{
  os << indent << "SweepThresholds:";
  for (int i = 0; i < f->GetNumberOfSweepThresholds(); ++i)
  {
    os << " " << f->GetSweepThreshold(i);
  }
  os << "\n" << indent << "MaxRingSize: " << f->GetMaxRingSize() << "\n";
  os << indent << "MultiFaceRemoval: " << f->GetMultiFaceRemoval() << "\n";
  os << indent << "MinimumImprovement: " << f->GetMinimumImprovement() << "\n";
}

template <typename Filter>
void PrintMotion(std::ostream& os, vtkIndent indent, Filter* f)
{
  os << indent << "RigidLayers: " << f->GetRigidLayers() << "\n";
  os << indent << "RelaxBelow: " << f->GetRelaxBelow() << "\n";
  os << indent << "MotionReach: " << f->GetMotionReach() << "\n";
}

template <typename Filter>
void PrintRemoval(std::ostream& os, vtkIndent indent, Filter* f)
{
  os << indent << "TypeIBreakPoint: " << f->GetTypeIBreakPoint() << "\n";
  os << indent << "TryAllRepairs: " << f->GetTryAllRepairs() << "\n";
  os << indent << "MaxPasses: " << f->GetMaxPasses() << "\n";
  os << indent << "PolishBelow: " << f->GetPolishBelow() << "\n";
  os << indent << "FlipPlanarBoundary: " << f->GetFlipPlanarBoundary() << "\n";
  os << indent << "ReconnectBetweenPasses: " << f->GetReconnectBetweenPasses() << "\n";
  os << indent << "ReconnectEachRepair: " << f->GetReconnectEachRepair() << "\n";
}
}

#endif
