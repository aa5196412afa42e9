// preCICE tutorial "perpendicular flap", the solid: the flap 0.1 x 1 m standing on the channel
// floor at x = 0, clamped there; its tip (0, 1) is a mesh node (the watch point).
// Physical groups: flap (surface), clamp (the foot, y = 0), interface (the three free sides).
SetFactory("OpenCASCADE");
Rectangle(1) = {-0.05, 0, 0, 0.1, 1};
Point(100) = {0, 1, 0};
BooleanFragments{ Surface{1}; Delete; }{ Point{100}; Delete; }
e = 1e-6;
clamp() = Curve In BoundingBox{-0.05 - e, -e, -1, 0.05 + e, e, 1};
free() = Curve In BoundingBox{-0.05 - e, -e, -1, 0.05 + e, 1 + e, 1};
free() -= clamp();
Physical Surface("flap") = Surface{:};
Physical Curve("clamp") = clamp();
Physical Curve("interface") = free();
Mesh.MeshSizeMax = 0.025;
