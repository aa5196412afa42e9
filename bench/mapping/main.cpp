// systole-bench-mapping: every mapping method on non-matching cylinder walls (quads -> triangles),
// 10^3 ... 10^6 vertices. Each case runs in a forked child, so its peak memory is its own.
//   systole-bench-mapping [--csv FILE] [--max VERTICES] [--repeat N]
// Prints a table, writes FILE (method,source_vertices,target_vertices,setup_s,map_s,peak_mib,
// max_error) and, where python3-matplotlib is installed, FILE with .png: error against time.
//   setup_s   Mapping::compute() (mesh validation, search structures, factorizations) [s]
//   map_s     one scalar Mapping::map(), median of --repeat runs [s]
//   peak_mib  peak resident memory of the child above what the two meshes took [MiB]
//   max_error max |mapped - exact| on the target of f = sin(2x + 0.5) cos(1.5y) + exp(z / 2)
// Threads: all cores (the mapping's own parallel loops); SYSTOLE_THREADS=1 for serial timings.
// Cases whose method name ends in "/1-thread" run with SYSTOLE_THREADS=1.
#include "BenchMeshes.hpp"
#include "coupler/mapping/MappingFactory.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

using namespace systole;

namespace {

struct Case {
  std::string label;
  config::MappingMethod method;
  std::size_t source, target;
  bool serial = false;
};

struct Result {
  double setup = 0, map = 0, peakMiB = 0, maxError = 0;
  std::size_t sourceVertices = 0, targetVertices = 0;
  char error[200] = {0};
};

double field(const double* p) {
  return std::sin(2 * p[0] + 0.5) * std::cos(1.5 * p[1]) + std::exp(0.5 * p[2]);
}

double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

Result measure(const Case& c, int repeat) {
  Result r;
  const mesh::Mesh source = bench::cylinderQuads("Fluid-Wall", c.source);
  const mesh::Mesh target = bench::cylinderTriangles("Solid-Wall", c.target);
  r.sourceVertices = source.vertexCount();
  r.targetVertices = target.vertexCount();
  std::vector<double> in(source.vertexCount()), out(target.vertexCount());
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = field(source.vertex(i));
  const double before = residentMiB();
  auto mapping = mapping::makeMapping(c.method, {});
  auto start = std::chrono::steady_clock::now();
  mapping->compute(source, target);
  r.setup = seconds(start);
  std::vector<double> times;
  for (int k = 0; k < repeat; ++k) {
    start = std::chrono::steady_clock::now();
    mapping->map(in, out, 1);
    times.push_back(seconds(start));
  }
  std::sort(times.begin(), times.end());
  r.map = times[times.size() / 2];
  for (std::size_t t = 0; t < out.size(); ++t)
    r.maxError = std::max(r.maxError, std::abs(out[t] - field(target.vertex(t))));
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  r.peakMiB = static_cast<double>(usage.ru_maxrss) / 1024 - before;
  return r;
}

// Runs the case in a child process: its peak memory is then its own, and a crash or an
// out-of-memory kill ends only that case.
Result runIsolated(const Case& c, int repeat) {
  int fds[2];
  if (pipe(fds) != 0) std::abort();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    if (c.serial) setenv("SYSTOLE_THREADS", "1", 1);
    Result r;
    try {
      r = measure(c, repeat);
    } catch (const std::exception& e) {
      std::snprintf(r.error, sizeof r.error, "%s", e.what());
    }
    [[maybe_unused]] const ssize_t n = write(fds[1], &r, sizeof r);
    _exit(0);
  }
  close(fds[1]);
  Result r;
  const ssize_t n = read(fds[0], &r, sizeof r);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (n != static_cast<ssize_t>(sizeof r)) {
    r = Result{};
    std::snprintf(r.error, sizeof r.error, "child died (status %d)", status);
  }
  return r;
}

/// The measured cases up to `largest` source vertices.
std::vector<Case> casesUpTo(std::size_t largest) {
  using M = config::MappingMethod;
  std::vector<Case> cases;
  for (std::size_t n : {1000ul, 10000ul, 100000ul, 1000000ul}) {
    if (n > largest) continue;
    cases.push_back({"nearest-neighbor", M::NearestNeighbor, n, n});
    cases.push_back({"nearest-projection", M::NearestProjection, n, n});
    if (n <= 3000) cases.push_back({"rbf-global", M::RbfGlobal, n, n});
    cases.push_back({"rbf-pum", M::RbfPum, n, n});
    if (n == 1000 && largest >= 3000) cases.push_back({"rbf-global", M::RbfGlobal, 3000, 3000});
  }
  if (largest >= 100000) { // the reference case
    cases.push_back({"nearest-neighbor", M::NearestNeighbor, 30000, 100000});
    cases.push_back({"nearest-projection", M::NearestProjection, 30000, 100000});
    cases.push_back({"rbf-pum", M::RbfPum, 30000, 100000});
    cases.push_back({"rbf-pum/1-thread", M::RbfPum, 30000, 100000, true});
  }
  return cases;
}

/// The plot beside the CSV (same name, .png), when the system Python is there.
void plot(const std::string& csv) {
  std::string png = csv;
  if (png.size() > 4 && png.ends_with(".csv")) png.resize(png.size() - 4);
  png += ".png";
  const std::string script = std::string(SYSTOLE_SOURCE_DIR) + "/bench/mapping/plot.py";
  const std::string command = "/usr/bin/python3 '" + script + "' '" + csv + "' '" + png + "'";
  if (access("/usr/bin/python3", X_OK) != 0) {
    std::printf("plot skipped: /usr/bin/python3 not found (Debian packages python3, "
                "python3-matplotlib)\n");
  } else if (std::system(command.c_str()) != 0) {
    std::printf("plot failed: %s\n", command.c_str());
  }
}

} // namespace

int main(int argc, char** argv) {
  std::string csv = "out/bench/mapping.csv";
  std::size_t largest = 1000000;
  int repeat = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--csv" && i + 1 < argc) csv = argv[++i];
    else if (a == "--max" && i + 1 < argc) largest = std::strtoul(argv[++i], nullptr, 10);
    else if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr, "usage: systole-bench-mapping [--csv FILE] [--max VERTICES] [--repeat N]\n");
      return 2;
    }
  }
  std::ofstream out(csv);
  if (!out) {
    std::fprintf(stderr, "systole-bench-mapping: cannot write %s\n", csv.c_str());
    return 1;
  }
  out << "method,source_vertices,target_vertices,setup_s,map_s,peak_mib,max_error\n";
  std::printf("%-20s %10s %10s %10s %10s %10s %11s\n", "method", "source", "target", "setup_s",
              "map_s", "peak_mib", "max_error");
  for (const Case& c : casesUpTo(largest)) {
    const Result r = runIsolated(c, c.source >= 1000000 ? std::min(repeat, 3) : repeat);
    if (r.error[0]) {
      std::printf("%-20s %10zu %10zu  failed: %s\n", c.label.c_str(), c.source, c.target, r.error);
      continue;
    }
    std::printf("%-20s %10zu %10zu %10.4f %10.5f %10.1f %11.3e\n", c.label.c_str(),
                r.sourceVertices, r.targetVertices, r.setup, r.map, r.peakMiB, r.maxError);
    std::fflush(stdout);
    char line[256];
    std::snprintf(line, sizeof line, "%s,%zu,%zu,%.6g,%.6g,%.1f,%.6g\n", c.label.c_str(),
                  r.sourceVertices, r.targetVertices, r.setup, r.map, r.peakMiB, r.maxError);
    out << line;
  }
  out.close();
  std::printf("wrote %s\n", csv.c_str());
  std::fflush(stdout); // before the plot's own output
  plot(csv);
  return 0;
}
