// Turek & Hron (2006) FSI benchmark, the fluid domain: the channel 2.5 x 0.41 m minus the rigid
// cylinder (centre (0.2, 0.2), radius 0.05) and the elastic flag (0.35 x 0.02 m, its tip
// A = (0.6, 0.2) a mesh vertex).
// Physical groups: inlet (x = 0), outlet (x = 2.5), walls (y = 0 and y = 0.41), cylinder (the
// arc around the fixed part), flag (the flag's three free sides: the coupling interface), fluid.
// Sizes: `near` at the cylinder and flag, growing to `far` 0.4 m away; scale them all with
// Mesh.MeshSizeFactor (the -coarse/-fine variants of this file do).
SetFactory("OpenCASCADE");
If (!Exists(near)) near = 0.006; EndIf
If (!Exists(far)) far = 0.04; EndIf
Rectangle(1) = {0, 0, 0, 2.5, 0.41};
Disk(2) = {0.2, 0.2, 0, 0.05};
Rectangle(3) = {0.2, 0.19, 0, 0.4, 0.02};
BooleanUnion(4) = { Surface{2}; Delete; }{ Surface{3}; Delete; };
BooleanDifference(5) = { Surface{1}; Delete; }{ Surface{4}; Delete; };
Point(100) = {0.6, 0.2, 0};
BooleanFragments{ Surface{5}; Delete; }{ Point{100}; Delete; }
e = 1e-6;
inlet() = Curve In BoundingBox{-e, -e, -1, e, 0.41 + e, 1};
outlet() = Curve In BoundingBox{2.5 - e, -e, -1, 2.5 + e, 0.41 + e, 1};
bottom() = Curve In BoundingBox{-e, -e, -1, 2.5 + e, e, 1};
top() = Curve In BoundingBox{-e, 0.41 - e, -1, 2.5 + e, 0.41 + e, 1};
cylinder() = Curve In BoundingBox{0.15 - e, 0.15 - e, -1, 0.25 + e, 0.25 + e, 1};
flag() = Curve In BoundingBox{0.24, 0.19 - e, -1, 0.6 + e, 0.21 + e, 1};
Physical Curve("inlet") = inlet();
Physical Curve("outlet") = outlet();
Physical Curve("walls") = {bottom(), top()};
Physical Curve("cylinder") = cylinder();
Physical Curve("flag") = flag();
Physical Surface("fluid") = Surface{:};
Field[1] = Distance;
Field[1].CurvesList = {cylinder(), flag()};
Field[1].NumPointsPerCurve = 200;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = near;
Field[2].SizeMax = far;
Field[2].DistMin = 0.01;
Field[2].DistMax = 0.4;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
