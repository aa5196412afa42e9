// Lumen of the elastic vessel for vessel-pressure-wave.yaml: radius 5 mm, 50 mm long (R, L).
// Groups: inlet (z = 0), outlet (z = L), wall (coupled), fluid.
//
// Tetrahedra from a cross-section extruded along z in layers of hz: near the wall `layers`
// rings, the first `first` thick and each next one `ratio` times thicker (structured, hoop
// spacing about h), inside them an unstructured disc of size h.
//
// Why the graded rings: on P1 cells the no-slip wall holds back every cell that touches it. On
// uniform 1.25 mm tetrahedra those cells were half of the lumen (the wall nodes' shape functions
// 27 % of it): pushed by a pressure gradient, the mesh carried the flow of a lumen about 17 %
// narrower, the core of a rigid tube ran 4-18 % off the inviscid speed, and the pressure wave
// travelled 5-6 % slower than the linear theory of validation/vessel.py. The real boundary
// layer is Stokes' of thickness sqrt(2 ν / ω) ≈ 0.1 mm at the sweep's frequencies (0.04 mm at
// E = 1e7); with a first ring of 0.06 mm the wall's cells are 2.4 % of the lumen (its nodes'
// share 1.2 %).
DefineConstant[ R = 0.005, L = 0.05, h = 0.00125, hz = 0.002 ];
DefineConstant[ layers = 4, first = 0.00006, ratio = 2.5 ];
hoop = Round(Pi * R / (2 * h));             // cells per quarter of the circle
t = first * (ratio^layers - 1) / (ratio - 1); // the rings' total thickness
r = R - t;
Point(1) = {0, 0, 0, h};
For q In {0:3}
  c = Cos(q * Pi / 2); s = Sin(q * Pi / 2);
  Point(10 + q) = {r * c, r * s, 0, h};
  Point(20 + q) = {R * c, R * s, 0, h};
EndFor
For q In {0:3}
  n = (q + 1) % 4;
  Circle(100 + q) = {10 + q, 1, 10 + n};   // the rings' inner edge
  Circle(200 + q) = {20 + q, 1, 20 + n};   // the wall
  Line(300 + q) = {20 + q, 10 + q};        // from the wall inward: thinnest ring first
EndFor
For q In {0:3}
  n = (q + 1) % 4;
  Curve Loop(400 + q) = {-(300 + q), 200 + q, 300 + n, -(100 + q)};
  Plane Surface(400 + q) = {400 + q};
  Transfinite Curve{100 + q, 200 + q} = hoop + 1;
  Transfinite Surface{400 + q};
EndFor
Transfinite Curve{300:303} = layers + 1 Using Progression ratio;
Curve Loop(500) = {100:103};
Plane Surface(500) = {500};
// Extruded triangles without Recombine become tetrahedra (three per prism).
wall[] = {}; outlet[] = {}; lumen[] = {};
For q In {0:3}
  out[] = Extrude {0, 0, L} { Surface{400 + q}; Layers{Round(L / hz)}; };
  // out[0] the far cap, out[1] the volume, then the sides in the loop's order: the wall is 2nd.
  outlet[] += out[0]; lumen[] += out[1]; wall[] += out[3];
EndFor
out[] = Extrude {0, 0, L} { Surface{500}; Layers{Round(L / hz)}; };
outlet[] += out[0]; lumen[] += out[1];
Physical Surface("wall") = {wall[]};
Physical Surface("outlet") = {outlet[]};
Physical Surface("inlet") = {400:403, 500};
Physical Volume("fluid") = {lumen[]};
