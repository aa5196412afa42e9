// The CSM1/CSM2 mesh study of tests/solid-fe on finer meshes (h = 4, 2, 1 mm): about a minute.
#define CSM_COARSEST_H 0.004
#include "../solid-fe/TurekHronCsmTest.cpp"
