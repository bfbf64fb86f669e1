#include "Quality/Predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace localremesh
{
int Orient3D(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const K::Point_3 pa(a[0], a[1], a[2]), pb(b[0], b[1], b[2]), pc(c[0], c[1], c[2]),
    pd(d[0], d[1], d[2]);
  // CGAL::orientation(p,q,r,s) is the sign of det[q-p, r-p, s-p].
  return static_cast<int>(CGAL::orientation(pa, pb, pc, pd));
}
} // namespace localremesh
