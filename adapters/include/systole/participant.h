/* systole/participant.h — C API over systole::Participant, for solvers in C or Fortran.
 *
 * Every function returns 0 on success and -1 on failure; systole_last_error() then holds the
 * one-line message (valid until the next call on the same handle). Semantics, call order and
 * buffer layouts are those of Participant.hpp: coordinates and vector data interleaved x y z,
 * vertex ids 0-based per mesh. Booleans are returned through int* (0 or 1).
 */
#ifndef SYSTOLE_PARTICIPANT_H
#define SYSTOLE_PARTICIPANT_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct systole_participant systole_participant;

/* Returns NULL on failure; the message is then in systole_last_error(NULL). */
systole_participant* systole_create(const char* name, const char* scene_path, int rank, int size);
/* Frees the handle (a handle destroyed before finalize tells the coupler it stopped early). */
void systole_destroy(systole_participant* p);
const char* systole_last_error(const systole_participant* p);

int systole_set_mesh_vertices(systole_participant* p, const char* mesh, int count,
                              const double* coordinates, int* ids);
/* One vertex: coordinates holds x y z; its id lands in *id. */
int systole_set_mesh_vertex(systole_participant* p, const char* mesh, const double* coordinates,
                            int* id);
int systole_get_mesh_vertex_size(systole_participant* p, const char* mesh, int* count);
/* *dimensions = 3 (meshes are 3D; 1D and 2D solvers pass 0 for unused coordinates). */
int systole_get_mesh_dimensions(systole_participant* p, const char* mesh, int* dimensions);
int systole_set_mesh_triangles(systole_participant* p, const char* mesh, int count, const int* ids);
int systole_set_mesh_quads(systole_participant* p, const char* mesh, int count, const int* ids);
/* count edges of a 2D interface; ids holds 2 x count vertex ids (a0 b0 a1 b1 ...). */
int systole_set_mesh_edges(systole_participant* p, const char* mesh, int count, const int* ids);
int systole_set_mesh_edge(systole_participant* p, const char* mesh, int first, int second);
int systole_get_data_dimensions(systole_participant* p, const char* mesh, const char* data,
                                int* dimensions);
/* *result = 1 when the scene has this participant write data on mesh, else 0. */
int systole_writes_data(systole_participant* p, const char* mesh, const char* data, int* result);

int systole_requires_initial_data(systole_participant* p, int* result);
int systole_initialize(systole_participant* p);
int systole_advance(systole_participant* p, double dt);
int systole_finalize(systole_participant* p);

int systole_is_coupling_ongoing(systole_participant* p, int* result);
int systole_is_time_window_complete(systole_participant* p, int* result);
int systole_get_max_time_step_size(systole_participant* p, double* dt);
/* Queries, as in C++: asking again gives the same answer until the next advance. */
int systole_requires_writing_checkpoint(systole_participant* p, int* result);
int systole_requires_reading_checkpoint(systole_participant* p, int* result);

/* count vertex ids; values holds dimensions x count doubles. */
int systole_write_data(systole_participant* p, const char* mesh, const char* data, int count,
                       const int* ids, const double* values);
int systole_read_data(systole_participant* p, const char* mesh, const char* data, int count,
                      const int* ids, double relative_read_time, double* values);

#ifdef __cplusplus
}
#endif
#endif
