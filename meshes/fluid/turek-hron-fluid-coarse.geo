// The Turek–Hron fluid domain of turek-hron-fluid.geo, coarse (sizes doubled near the structure):
// for the short test versions of the FSI scenes and a first look; about 2 300 triangles.
near = 0.012;
far = 0.06;
Include "turek-hron-fluid.geo";
