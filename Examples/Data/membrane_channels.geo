// Two rectangular channels separated by a flexible membrane (Moyle & Ventikos §3.1):
// the box [0, L] x [0, 2H] x [0, W], split at y = H by the membrane, an interior
// surface shared by both volumes (a conforming interface). The channels run along x.
//   Volume 1 (Physical 1): the lower channel, 0 < y < H
//   Volume 2 (Physical 2): the upper channel, H < y < 2H
// Physical Surfaces: 1 the membrane, 2 the bottom wall (y = 0), 3 the top wall
// (y = 2H), 4 the inlet (x = 0), 5 the outlet (x = L), 6 the side walls (z = 0, W).
// Mesh size lc: gmsh -3 -setnumber lc 0.1 membrane_channels.geo (or define lc first).
DefineConstant[ lc = {0.1, Name "Parameters/lc"} ];
DefineConstant[ L = {3, Name "Parameters/L"} ];
DefineConstant[ H = {1, Name "Parameters/H"} ];
DefineConstant[ W = {1, Name "Parameters/W"} ];

// The bottom wall, extruded up to the membrane, then the membrane up to the top wall:
// the membrane is the top of the first extrusion and the base of the second.
Point(1) = {0, 0, 0, lc};
Point(2) = {L, 0, 0, lc};
Point(3) = {L, 0, W, lc};
Point(4) = {0, 0, W, lc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
// out[0] top surface, out[1] volume, out[2..5] the sides along lines 1..4
lower[] = Extrude {0, H, 0} { Surface{1}; };
upper[] = Extrude {0, H, 0} { Surface{lower[0]}; };

Physical Volume(1) = {lower[1]};
Physical Volume(2) = {upper[1]};
Physical Surface(1) = {lower[0]};                  // membrane
Physical Surface(2) = {1};                         // bottom wall
Physical Surface(3) = {upper[0]};                  // top wall
Physical Surface(4) = {lower[5], upper[5]};        // inlet, x = 0 (side along line 4)
Physical Surface(5) = {lower[3], upper[3]};        // outlet, x = L (line 2)
Physical Surface(6) = {lower[2], upper[2], lower[4], upper[4]}; // z = 0 (line 1), z = W (line 3)
