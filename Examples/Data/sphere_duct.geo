// The paper's Fig. 11 case (Moyle & Ventikos, Sec. 3.1): a sphere in a square
// duct. The duct is 4 x 2 x 2 (x along it); the sphere, radius r, centred at
// (cx, cy, cz). Every number below can be set from the command line, e.g.
//   gmsh -3 -nt 1 -setnumber lc 0.2 -setnumber cx 1.8 -format msh2 -o duct.msh sphere_duct.geo
// (-nt 1: one thread, so the same numbers give the same mesh).
SetFactory("OpenCASCADE");
DefineConstant[ lc = 0.2, cx = 1.5, cy = 1, cz = 1, r = 0.3,
                length = 4, width = 2, height = 2 ];

Box(1) = {0, 0, 0, length, width, height};
Sphere(2) = {cx, cy, cz, r};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };

// A uniform size: the loop's target size is this edge length everywhere.
Mesh.CharacteristicLengthMax = lc;
Mesh.CharacteristicLengthMin = lc;
Mesh.CharacteristicLengthFromCurvature = 0;

e = 1e-6 * lc;
inlet()  = Surface In BoundingBox{-e, -e, -e, e, width + e, height + e};
outlet() = Surface In BoundingBox{length - e, -e, -e, length + e, width + e, height + e};
walls()  = Surface In BoundingBox{-e, -e, -e, length + e, e, height + e};
walls() += Surface In BoundingBox{-e, width - e, -e, length + e, width + e, height + e};
walls() += Surface In BoundingBox{-e, -e, -e, length + e, width + e, e};
walls() += Surface In BoundingBox{-e, -e, height - e, length + e, width + e, height + e};
sphere() = Surface In BoundingBox{cx - r - e, cy - r - e, cz - r - e, cx + r + e, cy + r + e, cz + r + e};

Physical Surface("inlet", 1) = {inlet()};
Physical Surface("outlet", 2) = {outlet()};
Physical Surface("walls", 3) = {walls()};
Physical Surface("sphere", 4) = {sphere()};
Physical Volume("fluid", 5) = {3};
