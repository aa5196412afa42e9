// Turek & Hron (2006) CSM benchmark: the elastic bar 0.35 x 0.02 m attached to the rigid cylinder
// of radius 0.05 m centred at (0.2, 0.2); the bar's tip point A = (0.6, 0.2) is a mesh node.
// Physical groups: bar (surface), clamp (the arc where the bar meets the cylinder), interface
// (the bar's free boundary, for coupling). Mesh size: Mesh.MeshSizeMax (override from the
// command line or the API).
SetFactory("OpenCASCADE");
Rectangle(1) = {0.2, 0.19, 0, 0.4, 0.02};
Disk(2) = {0.2, 0.2, 0, 0.05};
BooleanDifference(3) = { Surface{1}; Delete; }{ Surface{2}; Delete; };
Point(100) = {0.6, 0.2, 0};
// Splits the tip edge at A so A is a vertex of the mesh at every size.
BooleanFragments{ Surface{3}; Delete; }{ Point{100}; Delete; }
eps = 1e-6;
clamp() = Curve In BoundingBox{0.245, 0.185, -1, 0.2501, 0.215, 1};
all() = Curve In BoundingBox{0.2, 0.18, -1, 0.61, 0.22, 1};
free() = all();
free() -= clamp();
Physical Surface("bar") = Surface{:};
Physical Curve("clamp") = clamp();
Physical Curve("interface") = free();
Mesh.MeshSizeMax = 0.005;
