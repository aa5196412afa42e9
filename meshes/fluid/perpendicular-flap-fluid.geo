// preCICE tutorial "perpendicular flap", the fluid domain: the channel 6 x 4 m (x from -3 to 3,
// y from 0 to 4) minus the elastic flap 0.1 x 1 m standing on the floor at x = 0.
// Physical groups: inlet (x = -3), outlet (x = 3), walls (floor and ceiling), flap (its three
// free sides: the coupling interface), fluid.
// Sizes: `near` at the flap, growing to `far` 2 m away; Mesh.MeshSizeFactor scales them.
SetFactory("OpenCASCADE");
If (!Exists(near)) near = 0.05; EndIf
If (!Exists(far)) far = 0.3; EndIf
Rectangle(1) = {-3, 0, 0, 6, 4};
Rectangle(2) = {-0.05, 0, 0, 0.1, 1};
BooleanDifference(3) = { Surface{1}; Delete; }{ Surface{2}; Delete; };
e = 1e-6;
Physical Curve("inlet") = Curve In BoundingBox{-3 - e, -e, -1, -3 + e, 4 + e, 1};
Physical Curve("outlet") = Curve In BoundingBox{3 - e, -e, -1, 3 + e, 4 + e, 1};
floor() = Curve In BoundingBox{-3 - e, -e, -1, 3 + e, e, 1};
ceiling() = Curve In BoundingBox{-3 - e, 4 - e, -1, 3 + e, 4 + e, 1};
Physical Curve("walls") = {floor(), ceiling()};
flap() = Curve In BoundingBox{-0.05 - e, -e, -1, 0.05 + e, 1 + e, 1};
flap() -= floor();
Physical Curve("flap") = flap();
Physical Surface("fluid") = Surface{:};
Field[1] = Distance;
Field[1].CurvesList = {flap()};
Field[1].NumPointsPerCurve = 100;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = near;
Field[2].SizeMax = far;
Field[2].DistMin = 0.05;
Field[2].DistMax = 2;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
