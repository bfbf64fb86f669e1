#include "Repair/NodePlacement.h"

#include <algorithm>
#include <array>
#include <numeric>

namespace localremesh
{
namespace
{
/// Runs of the simplex, each from the best point of the one before (the
/// minimum is not smooth, and a simplex can stall on one of its ridges), and
/// steps of each. On the §3.2 cubes, the gmsh cubes and the sphere in a duct,
/// 1, 2, 4 and 8 runs gave the same results; on the raw sliver mesh one run
/// left fewer degenerate tets than two, in less time (bench/RESULTS-slivers.md).
constexpr int kRuns = 1;
constexpr int kSteps = 120;

struct StarFunction
{
  std::vector<std::array<Vec3, 4>> Corners; ///< the centre's corner is overwritten
  std::vector<int> Centre;                  ///< which corner of each tet

  /// The smallest objective of the tets with the centre at x, exact when it
  /// is above `floor`; otherwise some value at or below floor (where the
  /// search only asks whether x beats floor). The tet that was the smallest
  /// last time goes first: most points that lose, lose by it.
  double operator()(const Vec3& x, double floor = kInvalidTetQuality)
  {
    double minimum = kAboveEveryObjective;
    const std::size_t n = this->Corners.size(), first = this->Smallest;
    for (std::size_t k = 0; k < n && minimum > floor; ++k)
    {
      const std::size_t i = (first + k) % n;
      std::array<Vec3, 4>& p = this->Corners[i];
      p[this->Centre[i]] = x;
      // (a tet at or above the minimum so far, or at or below floor, is not
      // needed exactly)
      const double q = TetObjectiveWithin({ this->Objective, floor, minimum }, p[0], p[1], p[2], p[3]);
      if (q < minimum)
      {
        minimum = q;
        this->Smallest = i;
      }
    }
    return minimum;
  }
  localremesh::Objective Objective = localremesh::Objective::EAS;
  std::size_t Smallest = 0;
};

// A tenth of the mean edge length at the centre (its edges to the star's other corners).
double StepScale(const StarCorners& star, const Vec3& position)
{
  double scale = 0.0;
  for (std::size_t i = 0; i < star.Corners.size(); ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      scale += k == star.Centre[i] ? 0.0 : Norm(star.Corners[i][k] - position);
    }
  }
  return scale * (0.1 / (3.0 * star.Corners.size()));
}

// One step of Nelder-Mead, maximising (reflection 1, expansion 2, contraction
// and shrink 1/2) on the simplex x with values v; false once it has
// converged. (f exact only where it decides: a reflection below the worst
// point, an expansion below the reflection, a contraction below both are
// refused whatever their value.)
bool SimplexStep(StarFunction& f, double scale, std::array<Vec3, 4>& x, std::array<double, 4>& v)
{
  std::array<int, 4> order;
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return v[a] > v[b]; });
  const int hi = order[0], lo = order[3];
  if (v[hi] - v[lo] < 1e-12 && Norm(x[hi] - x[lo]) < 1e-9 * scale)
  {
    return false;
  }
  Vec3 mean = { 0, 0, 0 };
  for (int k = 0; k < 3; ++k)
  {
    mean = mean + (1.0 / 3.0) * x[order[k]];
  }
  const Vec3 r = mean + (mean - x[lo]);
  const double vr = f(r, v[lo]);
  if (vr > v[hi])
  {
    const Vec3 e = mean + 2.0 * (mean - x[lo]);
    const double ve = f(e, vr);
    x[lo] = ve > vr ? e : r;
    v[lo] = std::max(ve, vr);
  }
  else if (vr > v[order[2]])
  {
    x[lo] = r;
    v[lo] = vr;
  }
  else
  {
    const Vec3 c = vr > v[lo] ? mean + 0.5 * (r - mean) : mean + 0.5 * (x[lo] - mean);
    const double vc = f(c, std::max(vr, v[lo]));
    if (vc > std::max(vr, v[lo]))
    {
      x[lo] = c;
      v[lo] = vc;
    }
    else
    {
      for (int k = 1; k < 4; ++k)
      {
        x[order[k]] = x[hi] + 0.5 * (x[order[k]] - x[hi]);
        v[order[k]] = f(x[order[k]]);
      }
    }
  }
  return true;
}
} // namespace

double BestPosition(const TetMesh& mesh, const std::vector<Tet>& tets, Index centre, Objective objective,
  Vec3& position)
{
  StarCorners star;
  return star.Gather(mesh, tets, centre) ? BestPosition(star, objective, position) : kInvalidTetQuality;
}

double BestPosition(const StarCorners& star, Objective objective, Vec3& position)
{
  if (star.Empty())
  {
    return kInvalidTetQuality;
  }
  StarFunction f;
  f.Objective = objective;
  f.Corners = star.Corners;
  f.Centre = star.Centre;
  const double scale = StepScale(star, position);
  Vec3 best = position;
  double bestValue = f(best);
  for (int run = 0; run < kRuns; ++run)
  {
    std::array<Vec3, 4> x = { best, best, best, best };
    std::array<double, 4> v{};
    for (int k = 0; k < 3; ++k)
    {
      x[k + 1][k] += scale;
    }
    for (int k = 0; k < 4; ++k)
    {
      v[k] = k == 0 ? bestValue : f(x[k]);
    }
    for (int step = 0; step < kSteps && SimplexStep(f, scale, x, v); ++step)
    {
    }
    const int top = int(std::max_element(v.begin(), v.end()) - v.begin());
    if (v[top] > bestValue)
    {
      best = x[top];
      bestValue = v[top];
    }
  }
  position = best;
  return bestValue;
}
} // namespace localremesh
