// Straight rigid-or-elastic pipe, radius 5 mm, length 50 mm, tetrahedra of about 1.25 mm.
// Groups: inlet (z = 0), outlet (z = 0.05), wall, fluid.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 0.05, 0.005};
Physical Surface("wall") = {1};
Physical Surface("outlet") = {2};
Physical Surface("inlet") = {3};
Physical Volume("fluid") = {1};
Mesh.MeshSizeMin = 0.00125;
Mesh.MeshSizeMax = 0.00125;
