// The experiment of §3.2, Table 2: what each type's repair would give one tet.
#pragma once

#include "Repair/RepairCheck.h"
#include "Repair/TypeRepairs.h"

#include <array>
#include <vector>

namespace localremesh
{
/// What each repair would give tet t (the experiment of §3.2, Table 2): the
/// minimum quality over the union U of the cavities of all the plans, before,
/// and after each kind's best plan that fits (its new tets, the rest of U as it
/// is; lower than before when the repair lowers quality); NaN where a kind has
/// no plan that fits (none applies, locked, inverted, not conforming).
struct RepairComparison
{
  double Before = 0.0;
  std::array<double, TypeIV + 1> After{}; ///< index: the DegenerateType repaired (Type I-IV)
};
RepairComparison CompareRepairs(const TrackedMesh& mesh, const RatedTet& tet, const LockedFaceSet& locked,
  Objective objective, BreakPoint breakPoint);

} // namespace localremesh
