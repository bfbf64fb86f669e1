// The quality a topological operation maximises (the minimum of, over the tets
// it creates), one of the quality stage's own measures.
#pragma once

#include "Base/Vec3.h"

namespace localremesh
{
enum class Objective : int
{
  EAS = 0,    ///< equi-angle skewness with dihedral angles (Eq. 4), the paper's choice
  SF = 1,     ///< shape factor (Eq. 1)
  NSR = 2,    ///< normalised shape ratio 3r/R (Eq. 2)
  MinSine = 3 ///< smallest sine of the dihedral angles
};
constexpr int kNumberOfObjectives = int(Objective::MinSine) + 1;

/// The name shown for an objective ("EAS", ..., "Min sine of dihedral angles").
const char* ObjectiveName(Objective objective);

/// Value of a tet that is not positively oriented (exact test): below every
/// valid tet's value, so an operation that inverts a tet never wins, and one
/// that removes all inverted tets of a cavity always does.
constexpr double kInvalidTetQuality = -1.0;

/// Above every objective value (all are at most 1): the start of a minimum
/// over tets, and the minimum over none.
constexpr double kAboveEveryObjective = 2.0;

/// Objective value of tet (a, b, c, d); kInvalidTetQuality unless Orient3D > 0.
double TetObjective(Objective objective, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// An objective and the window [Low, High] (Low < High) a search asks about.
struct ObjectiveWindow
{
  Objective Of;
  double Low, High;
};

/// TetObjective clamped to the window: where a search only asks whether a tet
/// beats Low or falls under High, the value outside it does not matter. For
/// EAS, a tet clearly outside it is told by a polynomial arctangent and costs
/// no exact one; inside, the value is exact.
double TetObjectiveWithin(const ObjectiveWindow& window, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
} // namespace localremesh
