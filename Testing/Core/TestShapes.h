// Tetrahedra used by the core tests: the regular tet and the paper's Fig. 1
// construction (equilateral base of side 2, apex moved), giving Fig. 2's types.
#pragma once

#include "Base/Vec3.h"

#include <cmath>

namespace localremesh::fixtures
{
inline void Fig1Tet(const Vec3& apex, Vec3 (&p)[4])
{
  p[0] = { 0.0, 0.0, 0.0 };
  p[1] = { 2.0, 0.0, 0.0 };
  p[2] = { 1.0, std::sqrt(3.0), 0.0 };
  p[3] = apex;
}
/// The apex that makes the Fig. 1 tet regular.
inline Vec3 RegularApex()
{
  return { 1.0, std::sqrt(3.0) / 3.0, 2.0 * std::sqrt(2.0 / 3.0) };
}
// Flat apexes (height 0.02 over the base) for each Fig. 2 type.
inline Vec3 TypeIApex() { return { 1.0, -1.2, 0.02 }; }   // beyond edge 01: crossing diagonals
inline Vec3 TypeIIApex() { return { 1.0, 0.12, 0.02 }; }  // next to edge 01
inline Vec3 TypeIIIApex() { return { 1.0, std::sqrt(3.0) / 3.0, 0.02 }; } // over the centroid
inline Vec3 TypeIVApex() { return { 0.1, 0.08, 0.02 }; }  // next to node 0
} // namespace localremesh::fixtures
