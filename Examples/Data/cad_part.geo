// A machined part (a block with two bores, a through channel and a dome), meshed on its surface
// only, coarsely and by curvature as a CAD export would be: long thin triangles. bench/bench_slivers.py
// tetrahedralises it as it is (tetgen -pY: no node added), which makes a mesh of slivers.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 1, 0.6};
Cylinder(2) = {0.5, 0.5, -0.1, 0, 0, 0.8, 0.25};
Cylinder(3) = {1.5, 0.5, -0.1, 0, 0, 0.8, 0.15};
Cylinder(7) = {0, 0.5, 0.3, 4, 0, 0, 0.2};
Sphere(4) = {2.5, 0.5, 0.6, 0.3};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2,3,7}; Delete; };
BooleanUnion(6) = { Volume{5}; Delete; }{ Volume{4}; Delete; };
Mesh.MeshSizeMin = 0.01;
Mesh.MeshSizeMax = 2;
Mesh.MeshSizeFromCurvature = 16;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.Algorithm = 1;
