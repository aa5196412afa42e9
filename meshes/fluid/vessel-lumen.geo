// Lumen of the elastic vessel for vessel-pressure-wave.yaml: radius 5 mm, length 50 mm,
// tetrahedra of size h. Groups: inlet (z = 0), outlet (z = L), wall (coupled), fluid.
SetFactory("OpenCASCADE");
DefineConstant[ R = 0.005, L = 0.05, h = 0.00125 ];
Cylinder(1) = {0, 0, 0, 0, 0, L, R};
Physical Surface("wall") = {1};
Physical Surface("outlet") = {2};
Physical Surface("inlet") = {3};
Physical Volume("fluid") = {1};
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
