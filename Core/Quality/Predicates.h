// Exact geometric predicates (CGAL's filtered kernel: floating point when the
// result is certain, exact arithmetic otherwise). Near-flat tets are what this
// tool handles, so validity is never decided by a rounded determinant.
#pragma once

#include "Base/Vec3.h"

namespace localremesh
{
/// Sign of det[b-a, c-a, d-a]: +1 when d lies on the side of triangle (a,b,c)
/// that its right-handed normal points to (VTK's positive tetrahedron), -1 on
/// the other side, 0 when the four points are exactly coplanar.
int Orient3D(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
} // namespace localremesh
