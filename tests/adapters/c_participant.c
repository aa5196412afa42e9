/* The C half of CApiTest.cpp: one participant's whole run through the C API, in C, so that the
 * header compiles as C and every call is made the way a C solver makes it. Each window is done in
 * two half steps (subcycling). What the queries answered lands in `trace`:
 *   "v<vertices> d<dimensions> c<complete>;" after initialize, then per step
 *   "w<writing><writing again> r<reading><reading again> c<window complete>;".
 * Returns 0, or -1 with the failed call and its message in `trace`. */
#include "systole/participant.h"

#include <stdio.h>
#include <string.h>

static int failed(systole_participant* p, const char* call, char* trace, int room) {
  snprintf(trace, (size_t)room, "%s: %s", call, systole_last_error(p));
  systole_destroy(p);
  return -1;
}

#define CALL(expr)                                                                                 \
  if ((expr) != 0) return failed(p, #expr, trace, room)

int systole_test_c_participant(const char* scene, char* trace, int room) {
  systole_participant* p = systole_create("Solid", scene, 0, 1);
  if (!p) return failed(NULL, "systole_create", trace, room);
  const char* mesh = "Solid-Nodes";
  int ids[3];
  for (int i = 0; i < 3; ++i) {
    const double xyz[3] = {(double)i, 0.0, 0.0};
    CALL(systole_set_mesh_vertex(p, mesh, xyz, &ids[i]));
  }
  CALL(systole_set_mesh_edge(p, mesh, ids[0], ids[1]));
  CALL(systole_set_mesh_edge(p, mesh, ids[1], ids[2]));
  int vertices = 0, dimensions = 0, complete = 0;
  CALL(systole_get_mesh_vertex_size(p, mesh, &vertices));
  CALL(systole_get_mesh_dimensions(p, mesh, &dimensions));
  CALL(systole_initialize(p));
  CALL(systole_is_time_window_complete(p, &complete));
  int used = snprintf(trace, (size_t)room, "v%d d%d c%d;", vertices, dimensions, complete);

  double force[9], displacement[9] = {0};
  int ongoing = 0;
  CALL(systole_is_coupling_ongoing(p, &ongoing));
  while (ongoing) {
    int writing[2], reading[2];
    CALL(systole_requires_writing_checkpoint(p, &writing[0]));
    CALL(systole_requires_writing_checkpoint(p, &writing[1])); /* a query: the same again */
    double left = 0.0;
    CALL(systole_get_max_time_step_size(p, &left));
    const double dt = left > 0.06 ? left / 2 : left;
    CALL(systole_read_data(p, mesh, "Force", 3, ids, dt, force));
    CALL(systole_write_data(p, mesh, "Displacement", 3, ids, displacement));
    CALL(systole_advance(p, dt));
    CALL(systole_requires_reading_checkpoint(p, &reading[0]));
    CALL(systole_requires_reading_checkpoint(p, &reading[1]));
    CALL(systole_is_time_window_complete(p, &complete));
    if (used < room)
      used += snprintf(trace + used, (size_t)(room - used), "w%d%d r%d%d c%d;", writing[0],
                       writing[1], reading[0], reading[1], complete);
    CALL(systole_is_coupling_ongoing(p, &ongoing));
  }
  CALL(systole_finalize(p));
  systole_destroy(p);
  return 0;
}
