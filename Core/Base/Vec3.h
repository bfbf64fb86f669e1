// Small 3-vector helpers shared by the core algorithms.
#pragma once

#include <array>
#include <cmath>

namespace localremesh
{
using Vec3 = std::array<double, 3>;

inline Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
inline Vec3 operator*(double s, const Vec3& a)
{
  return { s * a[0], s * a[1], s * a[2] };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double Norm2(const Vec3& a)
{
  return Dot(a, a);
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}

/// The point a fraction t of the way from a to b.
inline Vec3 Lerp(const Vec3& a, const Vec3& b, double t)
{
  return a + t * (b - a);
}
} // namespace localremesh
