#include "Repair/StarKernel.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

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

double DeepestKernelPoint(const StarCorners& star, const Vec3& from, double reach, Vec3& position)
{
  position = from;
  if (star.Empty() || !(reach > 0.0))
  {
    return -reach;
  }
  // Variables u (the point is from + reach u, |u_i| <= 1) and s (the least
  // distance over reach, at most 1): maximise s subject to, for each plane,
  // n.u - s >= -(n.from + c) / reach. Scaled so that every number is of order
  // one whatever the mesh's units.
  using Program = CGAL::Quadratic_program<double>;
  Program lp(CGAL::LARGER, true, -1.0, true, 1.0);
  lp.set_l(3, false);
  lp.set_c(3, -1.0); // (the solver minimises)
  for (std::size_t i = 0; i < star.Corners.size(); ++i)
  {
    Vec3 n;
    double c;
    if (!OppositePlane(star.Corners[i], star.Centre[i], n, c))
    {
      return -reach;
    }
    const int row = int(i);
    for (int j = 0; j < 3; ++j)
    {
      lp.set_a(j, row, n[j]);
    }
    lp.set_a(3, row, -1.0);
    lp.set_b(row, -(Dot(n, from) + c) / reach);
  }
  const CGAL::Quadratic_program_solution<CGAL::Gmpzf> solution = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (!solution.is_optimal())
  {
    return -reach;
  }
  double value[4];
  auto v = solution.variable_values_begin();
  for (int j = 0; j < 4; ++j, ++v)
  {
    value[j] = CGAL::to_double(*v);
  }
  position = from + reach * Vec3{ value[0], value[1], value[2] };
  return reach * value[3];
}
} // namespace localremesh
