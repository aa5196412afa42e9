// The C API: each function forwards to systole::Participant and turns exceptions into -1 plus a
// stored message, because exceptions must not cross into C.
#include "systole/participant.h"
#include "systole/Participant.hpp"

#include <memory>
#include <string>

struct systole_participant {
  std::unique_ptr<systole::Participant> participant;
  std::string error;
};

namespace {
thread_local std::string createError;

template <typename F> int guarded(systole_participant* p, F&& f) {
  if (!p) {
    createError = "null systole_participant handle";
    return -1;
  }
  try {
    f(*p->participant);
    p->error.clear();
    return 0;
  } catch (const std::exception& e) {
    p->error = e.what();
    return -1;
  }
}
std::span<const int> ids(const int* data, int count) {
  return {data, static_cast<std::size_t>(count < 0 ? 0 : count)};
}
} // namespace

extern "C" {

systole_participant* systole_create(const char* name, const char* scene, int rank, int size) {
  try {
    auto handle = std::make_unique<systole_participant>();
    handle->participant = std::make_unique<systole::Participant>(name ? name : "",
                                                                 scene ? scene : "", rank, size);
    return handle.release();
  } catch (const std::exception& e) {
    createError = e.what();
    return nullptr;
  }
}

void systole_destroy(systole_participant* p) { delete p; }

const char* systole_last_error(const systole_participant* p) {
  return p ? p->error.c_str() : createError.c_str();
}

int systole_set_mesh_vertices(systole_participant* p, const char* mesh, int count,
                              const double* coordinates, int* out) {
  return guarded(p, [&](systole::Participant& s) {
    const std::size_t n = count < 0 ? 0 : static_cast<std::size_t>(count);
    s.setMeshVertices(mesh, {coordinates, 3 * n}, {out, n});
  });
}
int systole_set_mesh_vertex(systole_participant* p, const char* mesh, const double* coordinates,
                            int* id) {
  return guarded(p, [&](systole::Participant& s) { *id = s.setMeshVertex(mesh, {coordinates, 3}); });
}
int systole_get_mesh_vertex_size(systole_participant* p, const char* mesh, int* count) {
  return guarded(p, [&](systole::Participant& s) { *count = s.getMeshVertexSize(mesh); });
}
int systole_get_mesh_dimensions(systole_participant* p, const char* mesh, int* dimensions) {
  return guarded(p, [&](systole::Participant& s) { *dimensions = s.getMeshDimensions(mesh); });
}
int systole_set_mesh_triangles(systole_participant* p, const char* mesh, int count, const int* v) {
  return guarded(p, [&](systole::Participant& s) { s.setMeshTriangles(mesh, ids(v, 3 * count)); });
}
int systole_set_mesh_quads(systole_participant* p, const char* mesh, int count, const int* v) {
  return guarded(p, [&](systole::Participant& s) { s.setMeshQuads(mesh, ids(v, 4 * count)); });
}
int systole_set_mesh_edges(systole_participant* p, const char* mesh, int count, const int* v) {
  return guarded(p, [&](systole::Participant& s) { s.setMeshEdges(mesh, ids(v, 2 * count)); });
}
int systole_set_mesh_edge(systole_participant* p, const char* mesh, int first, int second) {
  return guarded(p, [&](systole::Participant& s) { s.setMeshEdge(mesh, first, second); });
}
int systole_get_data_dimensions(systole_participant* p, const char* mesh, const char* data,
                                int* dimensions) {
  return guarded(p, [&](systole::Participant& s) { *dimensions = s.getDataDimensions(mesh, data); });
}
int systole_writes_data(systole_participant* p, const char* mesh, const char* data, int* result) {
  return guarded(p, [&](systole::Participant& s) { *result = s.writesData(mesh, data) ? 1 : 0; });
}
int systole_requires_initial_data(systole_participant* p, int* result) {
  return guarded(p, [&](systole::Participant& s) { *result = s.requiresInitialData(); });
}
int systole_initialize(systole_participant* p) {
  return guarded(p, [&](systole::Participant& s) { s.initialize(); });
}
int systole_advance(systole_participant* p, double dt) {
  return guarded(p, [&](systole::Participant& s) { s.advance(dt); });
}
int systole_finalize(systole_participant* p) {
  return guarded(p, [&](systole::Participant& s) { s.finalize(); });
}
int systole_is_coupling_ongoing(systole_participant* p, int* result) {
  return guarded(p, [&](systole::Participant& s) { *result = s.isCouplingOngoing(); });
}
int systole_is_time_window_complete(systole_participant* p, int* result) {
  return guarded(p, [&](systole::Participant& s) { *result = s.isTimeWindowComplete(); });
}
int systole_get_max_time_step_size(systole_participant* p, double* dt) {
  return guarded(p, [&](systole::Participant& s) { *dt = s.getMaxTimeStepSize(); });
}
int systole_requires_writing_checkpoint(systole_participant* p, int* result) {
  return guarded(p, [&](systole::Participant& s) { *result = s.requiresWritingCheckpoint(); });
}
int systole_requires_reading_checkpoint(systole_participant* p, int* result) {
  return guarded(p, [&](systole::Participant& s) { *result = s.requiresReadingCheckpoint(); });
}
int systole_write_data(systole_participant* p, const char* mesh, const char* data, int count,
                       const int* v, const double* values) {
  return guarded(p, [&](systole::Participant& s) {
    const int dim = s.getDataDimensions(mesh, data);
    s.writeData(mesh, data, ids(v, count), {values, static_cast<std::size_t>(dim * count)});
  });
}
int systole_read_data(systole_participant* p, const char* mesh, const char* data, int count,
                      const int* v, double t, double* values) {
  return guarded(p, [&](systole::Participant& s) {
    const int dim = s.getDataDimensions(mesh, data);
    s.readData(mesh, data, ids(v, count), t, {values, static_cast<std::size_t>(dim * count)});
  });
}

} // extern "C"
