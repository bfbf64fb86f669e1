// Classical tetrahedron shape measures of the paper's §2.1 (Eqs. 1-4).
// All are finite for flat, zero-volume and inverted tets.
#pragma once

#include "TetGeometry.h"

namespace localremesh
{
/// Ideal dihedral angle of the regular tetrahedron, acos(1/3) = 70.53 deg (Eq. 4).
extern const double kIdealDihedral;

/// Eq. 1: sign(V) 12 (9 V^2)^(1/3) / sum l^2; 1 for the regular tet.
double ShapeFactor(const TetGeometry& g);
/// Eq. 2: 3 r / R (inradius over circumradius), in [0, 1]; 0 when flat.
double NormalizedShapeRatio(const TetGeometry& g);
/// Eq. 3 exactly as printed: V / sum l^2 (signed, dimension of a length).
double QS(const TetGeometry& g);
/// Dimensionless QS: 6 sqrt(2) V / l_rms^3, scaled to 1 for the regular tet
/// (the reciprocal of verdict's aspect gamma).
double QSNormalized(const TetGeometry& g);
/// Interior dihedral angle at each edge (kTetEdges order), radians in [0, pi].
/// Computed from |V| so that an inverted tet gets the angles of its mirror image.
void DihedralAngles(const TetGeometry& g, double angles[6]);
/// The smallest and largest of DihedralAngles(), evaluating two arctangents
/// instead of six (the angle is monotone in its normalised cosine).
void DihedralAngleRange(const TetGeometry& g, double& minAngle, double& maxAngle);
/// Smallest sine of the six dihedral angles: 0 when flat (either way), 0.943
/// for the regular tet. The usual objective of topological improvement.
double MinDihedralSine(const TetGeometry& g);
/// Eq. 4 with dihedral angles: 1 for the regular tet, 0 when flat.
double EquiangleSkew(double minDihedral, double maxDihedral);
} // namespace localremesh
