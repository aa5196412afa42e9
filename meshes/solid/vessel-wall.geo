// Elastic vessel wall for vessel-pressure-wave.yaml: a straight tube, inner radius 5 mm, wall
// 1 mm thick, 50 mm long, of structured hexahedra (4 quarter sectors, extruded along z).
// Groups: inner (the wetted surface, coupled), outer, ends (z = 0 and z = L, clamped), wall.
// Resolution: `hoop` cells per quarter, `radial` through the thickness, `axial` along z; change
// them from the command line (gmsh -setnumber hoop 12 ...) or in a copy of this file.
DefineConstant[ a = 0.005, b = 0.006, L = 0.05 ];
DefineConstant[ hoop = 8, radial = 2, axial = 50 ];
Point(1) = {0, 0, 0};
For q In {0:3}
  c = Cos(q * Pi / 2); s = Sin(q * Pi / 2);
  Point(10 + q) = {a * c, a * s, 0};
  Point(20 + q) = {b * c, b * s, 0};
EndFor
For q In {0:3}
  n = (q + 1) % 4;
  Circle(100 + q) = {10 + q, 1, 10 + n};   // inner arc
  Circle(200 + q) = {20 + q, 1, 20 + n};   // outer arc
  Line(300 + q) = {10 + q, 20 + q};        // radial line
EndFor
For q In {0:3}
  n = (q + 1) % 4;
  Curve Loop(400 + q) = {300 + q, 200 + q, -(300 + n), -(100 + q)};
  Plane Surface(400 + q) = {400 + q};
  Transfinite Curve{100 + q, 200 + q} = hoop + 1;
  Transfinite Surface{400 + q};
  Recombine Surface{400 + q};
EndFor
Transfinite Curve{300:303} = radial + 1;
inner[] = {}; outer[] = {}; far[] = {}; vol[] = {};
For q In {0:3}
  out[] = Extrude {0, 0, L} { Surface{400 + q}; Layers{axial}; Recombine; };
  // out[0] the far cap, out[1] the volume, then the sides in the loop's order:
  // radial q, outer arc, radial q+1, inner arc.
  far[] += out[0]; vol[] += out[1]; outer[] += out[3]; inner[] += out[5];
EndFor
Physical Surface("inner") = {inner[]};
Physical Surface("outer") = {outer[]};
Physical Surface("ends") = {400:403, far[]};
Physical Volume("wall") = {vol[]};
