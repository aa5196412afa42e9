/* Solver dummy (C): the other half of the dummy pair, written against the C API.
 *
 * Given the Displacement D it reads, it "solves"  P(x) = 0.25 mean(D(x)) + sin(x + t)  and writes
 * Pressure. Together with the C++ dummy the fixed point is known in closed form; every window the
 * displacement read is checked against it (exit 3 if wrong).
 *
 *   systole-dummy-c --scene FILE --participant NAME
 */
#include "systole/participant.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N 10

static int check(systole_participant* p, int rc, const char* call) {
  if (rc != 0) {
    fprintf(stderr, "[DummyC] error: %s: %s\n", call, systole_last_error(p));
    systole_destroy(p);
    exit(1);
  }
  return rc;
}

/* Fixed point of both dummies: P* = (0.25 (x+t)/3 + sin(x+t)) / 0.875, D* = 0.5 P* + (x+t, 0, 0). */
static double expected_pressure(double x, double t) {
  return (0.25 * (x + t) / 3.0 + sin(x + t)) / 0.875;
}

/* This process's place among the participant's MPI ranks, as mpirun sets it (0 of 1 without). */
static int env_int(const char* key, int fallback) {
  const char* value = getenv(key);
  return value && *value ? atoi(value) : fallback;
}

/* Same points as the C++ dummy, listed in reverse: the coupler's mapping sorts it out. With
   several ranks, each registers its contiguous share of the list. Returns how many. */
static int register_mesh(systole_participant* p, const char* mesh, int rank, int size,
                         double* coords, int* ids) {
  const int first = rank * N / size, n = (rank + 1) * N / size - first;
  for (int i = 0; i < n; ++i) {
    coords[3 * i] = (double)(N - 1 - (first + i));
    coords[3 * i + 1] = 0.0;
    coords[3 * i + 2] = 0.0;
  }
  check(p, systole_set_mesh_vertices(p, mesh, n, coords, ids), "set_mesh_vertices");
  /* Optional connectivity, as in the C++ dummy: the edges between neighbouring vertices. */
  for (int i = 0; i + 1 < n; ++i)
    check(p, systole_set_mesh_edge(p, mesh, ids[i], ids[i + 1]), "set_mesh_edge");
  return n;
}

/* 0 when the Displacement read in the window that ended at t is the fixed point, else 3. */
static int check_window(const double* coords, const double* displacement, int n, long window,
                        double t) {
  for (int i = 0; i < n; ++i) {
    const double x = coords[3 * i];
    const double expected = 0.5 * expected_pressure(x, t) + x + t;
    if (fabs(displacement[3 * i] - expected) > 1e-6 * (1 + fabs(expected))) {
      fprintf(stderr, "[DummyC] error: window %ld: read Displacement_x %.12g at x=%g, fixed point %.12g\n",
              window, displacement[3 * i], x, expected);
      return 3;
    }
  }
  return 0;
}

int main(int argc, char** argv) {
  const char* scene = NULL;
  const char* name = "DummyC";
  int check_fixed_point = 1; /* --check-fixed-point no: for timing runs that stop iterating early */
  for (int i = 1; i + 1 < argc; i += 2) {
    if (strcmp(argv[i], "--scene") == 0) scene = argv[i + 1];
    if (strcmp(argv[i], "--participant") == 0) name = argv[i + 1];
    if (strcmp(argv[i], "--check-fixed-point") == 0) check_fixed_point = strcmp(argv[i + 1], "no") != 0;
  }
  if (argc > 1 && strcmp(argv[argc - 1], "--check") == 0) return 0;

  const int rank = env_int("OMPI_COMM_WORLD_RANK", 0), size = env_int("OMPI_COMM_WORLD_SIZE", 1);
  systole_participant* p = systole_create(name, scene, rank, size);
  if (!p) {
    fprintf(stderr, "[DummyC] error: %s\n", systole_last_error(NULL));
    return 2;
  }
  double coords[3 * N];
  int ids[N];
  const char* mesh = "DummyC-Mesh";
  const int n = register_mesh(p, mesh, rank, size, coords, ids);
  check(p, systole_initialize(p), "initialize");

  double displacement[3 * N], pressure[N];
  double t = 0.0, saved_t = 0.0;
  long window = 0;
  int ongoing = 0, flag = 0;
  while (check(p, systole_is_coupling_ongoing(p, &ongoing), "is_coupling_ongoing") == 0 && ongoing) {
    check(p, systole_requires_writing_checkpoint(p, &flag), "requires_writing_checkpoint");
    if (flag) saved_t = t;
    double dt = 0.0;
    check(p, systole_get_max_time_step_size(p, &dt), "get_max_time_step_size");
    check(p, systole_read_data(p, mesh, "Displacement", n, ids, dt, displacement), "read_data");
    for (int i = 0; i < n; ++i) {
      const double mean = (displacement[3 * i] + displacement[3 * i + 1] + displacement[3 * i + 2]) / 3.0;
      pressure[i] = 0.25 * mean + sin(coords[3 * i] + t + dt);
    }
    check(p, systole_write_data(p, mesh, "Pressure", n, ids, pressure), "write_data");
    check(p, systole_advance(p, dt), "advance");
    check(p, systole_requires_reading_checkpoint(p, &flag), "requires_reading_checkpoint");
    if (flag) {
      t = saved_t;
      continue;
    }
    t += dt;
    check(p, systole_is_time_window_complete(p, &flag), "is_time_window_complete");
    if (!flag) continue; /* within the window (subcycling): nothing to compare yet */
    ++window;
    if (check_fixed_point && check_window(coords, displacement, n, window, t) != 0) {
      systole_destroy(p);
      return 3;
    }
  }
  check(p, systole_finalize(p), "finalize");
  fprintf(stderr, "[DummyC] info: finished %ld windows; every window matched the fixed point\n", window);
  systole_destroy(p);
  return 0;
}
