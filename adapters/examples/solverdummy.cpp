// Solver dummy (C++): the smallest complete participant, and the porting guide in code.
// A third-party solver follows the same five steps; see adapters/examples/README.md.
//
// Physics stand-in: on its mesh (vertices at x = 0..n-1) this dummy "solves"
//     D(x) = 0.5 P(x) (1, 1, 1) + (x + t, 0, 0)
// for the Displacement it writes, given the Pressure P it reads. The C dummy solves the other
// half; the fixed point of both is known in closed form, so each dummy checks at the end of every
// window that the coupled values it read are that fixed point (exit 3 if not).
//
//   systole-dummy-cpp --scene FILE --participant NAME [--crash-at-window K] [--sleep-ms MS]
//                     [--check-fixed-point no]   (for timing runs that stop iterating early)
#include "systole/Participant.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace {
/// This process's place among the participant's MPI ranks, as mpirun sets it (0 of 1 without).
int envInt(const char* key, int fallback) {
  const char* value = std::getenv(key);
  return value && *value ? std::atoi(value) : fallback;
}

// Closed-form coupled fixed point of both dummies (see solverdummy.c for the other half).
double expectedPressure(double x, double t) {
  const double meanU = (x + t) / 3.0;
  return (0.25 * meanU + std::sin(x + t)) / 0.875;
}

struct Options {
  std::string scene, name = "DummyCpp";
  long crashAt = -1, sleepMs = 0;
  bool checkFixedPoint = true;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--scene") o.scene = argv[i + 1];
    else if (key == "--participant") o.name = argv[i + 1];
    else if (key == "--crash-at-window") o.crashAt = std::atol(argv[i + 1]);
    else if (key == "--sleep-ms") o.sleepMs = std::atol(argv[i + 1]);
    else if (key == "--check-fixed-point") o.checkFixedPoint = std::strcmp(argv[i + 1], "no") != 0;
  }
  return o;
}

/// This rank's interface: vertices x = first .. first + n - 1 on the x axis.
struct Interface {
  std::string mesh = "DummyCpp-Mesh";
  std::vector<double> coords;
  std::vector<systole::VertexID> ids;
};

// 2. Register the interface mesh: 10 vertices, or this rank's contiguous share of them.
Interface registerMesh(systole::Participant& p, int rank, int size) {
  Interface in;
  const int total = 10, first = rank * total / size, n = (rank + 1) * total / size - first;
  for (int i = first; i < first + n; ++i) in.coords.insert(in.coords.end(), {double(i), 0.0, 0.0});
  in.ids.resize(n);
  p.setMeshVertices(in.mesh, in.coords, in.ids);
  // Optional connectivity, here that of a 2D solver's interface: the edges between neighbouring
  // vertices of this rank. Nearest-neighbor mapping does not need them; the coupler's check that
  // both interfaces meet measures with them, and nearest-projection would project onto them.
  for (int i = 0; i + 1 < n; ++i) p.setMeshEdge(in.mesh, in.ids[i], in.ids[i + 1]);
  return in;
}

/// Whether the Pressure read in the window that ended at t is the coupled fixed point.
bool atFixedPoint(const Interface& in, const std::vector<double>& pressure, long window, double t) {
  for (std::size_t i = 0; i < pressure.size(); ++i) {
    const double expected = expectedPressure(in.coords[3 * i], t);
    if (std::abs(pressure[i] - expected) > 1e-6 * (1 + std::abs(expected))) {
      systole::log::error("window ", window, ": read Pressure ", pressure[i], " at x=",
                          in.coords[3 * i], ", the coupled fixed point is ", expected);
      return false;
    }
  }
  return true;
}

// 4. The coupling loop: checkpoint, read, solve, write, advance, restore or accept. Returns the
// windows completed, or -1 when one missed the fixed point.
long couple(systole::Participant& p, const Interface& in, const Options& o) {
  const std::size_t n = in.ids.size();
  std::vector<double> pressure(n, 0.0), displacement(3 * n), saved(3 * n);
  double t = 0.0, savedT = 0.0;
  long window = 0;
  while (p.isCouplingOngoing()) {
    if (p.requiresWritingCheckpoint()) {
      saved = displacement;
      savedT = t;
    }
    const double dt = p.getMaxTimeStepSize();
    p.readData(in.mesh, "Pressure", in.ids, dt, pressure);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = in.coords[3 * i];
      displacement[3 * i + 0] = 0.5 * pressure[i] + x + (t + dt);
      displacement[3 * i + 1] = 0.5 * pressure[i];
      displacement[3 * i + 2] = 0.5 * pressure[i];
    }
    p.writeData(in.mesh, "Displacement", in.ids, displacement);
    if (o.crashAt >= 0 && window == o.crashAt) std::raise(SIGKILL); // for the crash test
    if (o.sleepMs > 0) std::this_thread::sleep_for(std::chrono::milliseconds(o.sleepMs));
    p.advance(dt);
    if (p.requiresReadingCheckpoint()) {
      displacement = saved;
      t = savedT;
      continue;
    }
    t += dt;
    ++window;
    if (p.isTimeWindowComplete() && o.checkFixedPoint && !atFixedPoint(in, pressure, window, t))
      return -1;
  }
  return window;
}
} // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  if (argc > 1 && std::strcmp(argv[argc - 1], "--check") == 0) return 0; // no settings to check
  try {
    // 1. Create the participant from the scene.
    const int rank = envInt("OMPI_COMM_WORLD_RANK", 0), size = envInt("OMPI_COMM_WORLD_SIZE", 1);
    systole::Participant p(options.name, options.scene, rank, size);
    const Interface in = registerMesh(p, rank, size);
    // 3. Initialize: connects and waits for the coupler.
    p.initialize();
    const long windows = couple(p, in, options);
    if (windows < 0) return 3;
    // 5. Finalize.
    p.finalize();
    systole::log::info("finished ", windows, " windows; every window matched the fixed point");
    return 0;
  } catch (const systole::ConfigError& e) {
    systole::log::error(e.what());
    return 2;
  } catch (const std::exception& e) {
    systole::log::error(e.what());
    return 1;
  }
}
