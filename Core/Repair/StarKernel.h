// Beyond the paper: where a node can go so that every tet around it is
// positive. A tet with the node at x has the signed volume of an affine
// function of x, so the kernel of the star (the points where all are positive)
// is the intersection of half-spaces, and the point deepest inside it (the
// centre of the largest ball between the planes of the faces opposite the
// node) is a linear programme (Freitag & Plassmann's untangling, with the
// distance to each plane for the volume). Untangling.h uses it.
#pragma once

#include "Repair/StarCorners.h"

namespace localremesh
{
/// Finds the point within `reach` of `from` (in each coordinate) whose least
/// signed distance to the planes of the star's faces opposite its node, on the
/// side that makes each tet positive, is largest, solved exactly (CGAL's linear
/// programming over GMP floats). Puts it in `position` and returns that
/// distance: positive, the point is inside the kernel with a ball of that
/// radius around it; zero or less, the kernel is empty within reach and the
/// point is the least bad one. Returns -reach, `position` = `from`, for an
/// empty star or one with a degenerate face opposite the node.
double DeepestKernelPoint(const StarCorners& star, const Vec3& from, double reach, Vec3& position);

/// The least signed distance of x to those planes (what DeepestKernelPoint
/// maximises); -infinity for a degenerate face.
double KernelDepth(const StarCorners& star, const Vec3& x);
} // namespace localremesh
