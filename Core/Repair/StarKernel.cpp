#include "Repair/StarKernel.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <algorithm>
#include <exception>
#include <cmath>
#include <limits>

namespace localremesh
{
namespace
{
/// The unit normal n and offset c of the plane of the face opposite corner k
/// of tet p, so that n.x + c is the signed distance of x to it, positive where
/// the tet with corner k at x is positive (Orient3D's sign, det[p1-p0, p2-p0,
/// p3-p0]). False for a degenerate face.
bool OppositePlane(std::array<Vec3, 4> p, int k, Vec3& n, double& c)
{
  // Orient3D is alternating: corner k swapped into the last place flips the
  // sign unless it was there, and then det = (x - q0).((q1 - q0) x (q2 - q0)).
  std::swap(p[k], p[3]);
  const Vec3 g = Cross(p[1] - p[0], p[2] - p[0]);
  const double length = Norm(g);
  if (!(length > 0.0))
  {
    return false;
  }
  n = ((k == 3 ? 1.0 : -1.0) / length) * g;
  c = -Dot(n, p[0]);
  return true;
}
} // namespace

double KernelDepth(const StarCorners& star, const Vec3& x)
{
  double depth = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < star.Corners.size(); ++i)
  {
    Vec3 n;
    double c;
    if (!OppositePlane(star.Corners[i], star.Centre[i], n, c))
    {
      return -std::numeric_limits<double>::infinity();
    }
    depth = std::min(depth, Dot(n, x) + c);
  }
  return depth;
}

namespace
{
// The rows g.y >= h of the programme P (see DeepestKernelPoint): one per
// plane of the star, one per bound; false for a star with a flat face.
bool KernelRows(const StarCorners& star, const Vec3& from, double reach, std::vector<std::array<double, 4>>& g,
  std::vector<double>& h)
{
  for (std::size_t i = 0; i < star.Corners.size(); ++i)
  {
    Vec3 n;
    double c;
    if (!OppositePlane(star.Corners[i], star.Centre[i], n, c))
    {
      return false;
    }
    g.push_back({ n[0], n[1], n[2], -1.0 });
    h.push_back(-(Dot(n, from) + c) / reach);
  }
  for (int j = 0; j < 3; ++j)
  {
    std::array<double, 4> low{}, high{};
    low[j] = 1.0;   // u_j >= -1
    high[j] = -1.0; // -u_j >= -1
    g.push_back(low);
    h.push_back(-1.0);
    g.push_back(high);
    h.push_back(-1.0);
  }
  g.push_back({ 0.0, 0.0, 0.0, -1.0 }); // -s >= -1
  h.push_back(-1.0);
  return true;
}

// The dual D of the rows solved exactly; its optimality certificate, P's
// optimum y (false when there is none, or CGAL's check failed: never a crash).
bool SolveDual(const std::vector<std::array<double, 4>>& g, const std::vector<double>& h, std::array<double, 4>& y)
{
  using Program = CGAL::Quadratic_program<double>;
  Program dual(CGAL::EQUAL, true, 0.0, false, 0.0);
  for (std::size_t r = 0; r < g.size(); ++r)
  {
    for (int k = 0; k < 4; ++k)
    {
      if (g[r][k] != 0.0)
      {
        dual.set_a(int(r), k, g[r][k]);
      }
    }
    dual.set_c(int(r), -h[r]);
  }
  dual.set_b(3, -1.0);
  // Full (filtered) pricing: the default partial pricing fails one of its
  // own preconditions on some of these programmes (seen in the fuzz cases'
  // debug build), which would throw.
  CGAL::Quadratic_program_options options;
  options.set_pricing_strategy(CGAL::QP_FILTERED_DANTZIG);
  try
  {
    const CGAL::Quadratic_program_solution<CGAL::Gmpzf> solution =
      CGAL::solve_linear_program(dual, CGAL::Gmpzf(), options);
    if (!solution.is_optimal())
    {
      return false;
    }
    auto lambda = solution.optimality_certificate_begin();
    for (int k = 0; k < 4; ++k, ++lambda)
    {
      y[k] = CGAL::to_double(*lambda);
    }
  }
  catch (const std::exception&)
  {
    return false;
  }
  return true;
}
} // namespace

double DeepestKernelPoint(const StarCorners& star, const Vec3& from, double reach, Vec3& position)
{
  position = from;
  if (star.Empty() || !(reach > 0.0))
  {
    return -reach;
  }
  // The programme P in y = (u, s), the point from + reach u, |u_i| <= 1, and
  // s the least distance over reach (at most 1; scaled so that every number
  // is of order one whatever the mesh's units): maximise s subject to rows
  // g.y >= h, one per plane (n.u - s >= -(n.from + c) / reach) and one per
  // bound. It has 4 variables and many rows, and the solver's basis grows
  // with the rows (seen: one exact solve of a 12-tet tangle's star taking
  // minutes), so it solves the dual D instead, 4 equations in a variable per
  // row: minimise -h.l subject to sum_r l_r g_r = -(0, 0, 0, 1), l >= 0.
  // D's optimality certificate is y (CGAL's sign convention for this form:
  // its last entry is D's optimal value, the largest s; tested against a grid).
  std::vector<std::array<double, 4>> g;
  std::vector<double> h;
  std::array<double, 4> y{};
  if (!KernelRows(star, from, reach, g, h) || !SolveDual(g, h, y))
  {
    return -reach;
  }
  Vec3 u = { y[0], y[1], y[2] };
  for (double& x : u)
  {
    x = std::clamp(x, -1.0, 1.0); // (rounding of the exact values)
  }
  position = from + reach * u;
  return KernelDepth(star, position);
}
} // namespace localremesh
