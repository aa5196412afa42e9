// 2D channel 0.1 m × 0.01 m (a vessel section), triangles of about 1 mm.
// Groups: inlet (x = 0), outlet (x = 0.1), top, bottom, fluid.
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 0.1, 0.01};
Physical Curve("bottom") = {1};
Physical Curve("outlet") = {2};
Physical Curve("top") = {3};
Physical Curve("inlet") = {4};
Physical Surface("fluid") = {1};
Mesh.MeshSizeMax = 0.001;
