// systole-bench-transport: exchange latency and bandwidth of the coupling transports.
//   systole-bench-transport [--csv FILE] [--max VERTICES]
// Rows (CSV columns transport,vertices,raw_s,coupler_s,ratio):
//   tcp, unix, mpi-port   one exchange (Advance of n x 3 doubles out, Step of the same back,
//                   protocol encode/decode and the channel's IoThread included) against the raw
//                   ping-pong of the same bytes in the same run (plain TCP or Unix-domain socket /
//                   plain MPI_Send). Median.
//   2ranks-gather-tcp, 2ranks-each-tcp   a participant on 2 ranks (halves of n) over TCP: rank 0
//                   gathers and talks alone, or each rank talks (what ParticipantHub does);
//                   raw_s = the 1-rank tcp exchange of the same n, coupler_s = the 2-rank one.
//   dummies-tcp, dummies-unix, dummies-mpi-port   `systole run` of the solver dummies, 1000 windows x 2
//                   iterations: coupler_s = coupler wall time per iteration (sum of the windows'
//                   wall_s over all iterations), raw_s = the reference library's 0.21 ms per
//                   iteration on the same case; target ratio <= 0.5.
// The MPI rows run in a child job (mpirun -np 2 of this executable with --mpi-worker FILE).
#include "Exchange.hpp"
#include "common/transport/Address.hpp"
#include "common/transport/BufferMemory.hpp"
#include "common/transport/MpiEngine.hpp"

#include <mpi.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace systole;
namespace fs = std::filesystem;

namespace {

struct Row {
  std::string transport;
  std::size_t vertices = 0;
  double raw = 0.0, coupler = 0.0;
};

int repeatFor(std::size_t n) { return n <= 10000 ? 200 : n <= 100000 ? 40 : 8; }

std::vector<std::size_t> sizes(std::size_t max) {
  std::vector<std::size_t> out;
  for (std::size_t n = 1000; n <= max; n *= 10) out.push_back(n);
  return out;
}

std::string self() { return fs::read_symlink("/proc/self/exe").string(); }

int mpiWorker(const std::string& file, std::size_t max) {
  std::vector<Row> rows;
  for (std::size_t n : sizes(max)) {
    const bench::Timing t = bench::timeMpi(n, repeatFor(n));
    rows.push_back({"mpi-port", n, t.raw, t.coupler});
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 1) {
    std::ofstream out(file);
    for (const auto& r : rows) out << r.vertices << ' ' << r.raw << ' ' << r.coupler << '\n';
  }
  transport::MpiEngine::shutdown(0);
  return 0;
}

/// Seconds of coupler wall time per coupling iteration in a dummies run over `listen`.
double dummiesPerIteration(const std::string& listen) {
  const fs::path dir = fs::temp_directory_path() / ("systole-bench-transport-" + listen);
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Convergence is unreachable, so every window takes max-iterations = 2 iterations.
  std::ofstream(dir / "scene.yaml")
      << "scene: bench-dummies\ntime: {window: 0.001, end: 1.0}\n"
      << "coupler: {listen: " << (listen == "tcp" ? transport::TcpAddress{"127.0.0.1", 0}.toString() : listen) << "}\n"
      << "participants:\n"
      << "  DummyCpp: {solver: systole-dummy-cpp, mesh: DummyCpp-Mesh, args: [--scene, '{scene}', "
         "--participant, '{participant}', --check-fixed-point, 'no']}\n"
      << "  DummyC: {solver: systole-dummy-c, mesh: DummyC-Mesh, args: [--scene, '{scene}', "
         "--participant, '{participant}', --check-fixed-point, 'no']}\n"
      << "coupling:\n  scheme: serial-implicit\n  order: [DummyCpp, DummyC]\n  exchange:\n"
      << "    - {data: Displacement, from: DummyCpp, to: DummyC}\n"
      << "    - {data: Pressure, from: DummyC, to: DummyCpp}\n"
      << "  convergence: [{data: Pressure, relative: 1.0e-300}]\n  max-iterations: 2\n";
  const std::string command = "SYSTOLE_OUTPUT_DIR=" + dir.string() + " " +
                              (fs::path(self()).parent_path() / "systole").string() + " run " +
                              (dir / "scene.yaml").string() + " > " + (dir / "run.log").string() + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::fprintf(stderr, "dummies run over %s failed, see %s\n", listen.c_str(), (dir / "run.log").c_str());
    return 0.0;
  }
  std::ifstream csv(dir / "iterations.csv");
  std::string line;
  std::getline(csv, line);
  double wall = 0.0;
  long iterations = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    iterations += std::stol(cells.at(2));
    wall += std::stod(cells.back());
  }
  fs::remove_all(dir);
  return iterations > 0 ? wall / static_cast<double>(iterations) : 0.0;
}

/// The MPI rows, from a child job: MPI_Init once per process, and the job needs two ranks.
void addMpiRows(std::vector<Row>& rows, std::size_t max) {
  const std::string mpiFile = (fs::temp_directory_path() / "systole-bench-transport-mpi.txt").string();
  const std::string mpiLog = (fs::temp_directory_path() / "systole-bench-transport-mpi.log").string();
  const std::string mpirun = "mpirun -np 2 --oversubscribe " + self() + " --mpi-worker " + mpiFile +
                             " --max " + std::to_string(max) + " > " + mpiLog + " 2>&1";
  if (std::system(mpirun.c_str()) != 0) {
    std::fprintf(stderr, "the MPI part failed (its output: %s): %s\n", mpiLog.c_str(), mpirun.c_str());
    return;
  }
  std::ifstream in(mpiFile);
  Row r{"mpi-port"};
  while (in >> r.vertices >> r.raw >> r.coupler) rows.push_back(r);
}

/// Parallel participant (2 ranks) over TCP: "rank 0 gathers" against "each rank talks", the
/// same exchange; raw_s = the 1-rank coupler exchange of the same size, already in `rows`.
void addTwoRankRows(std::vector<Row>& rows, std::size_t max) {
  for (std::size_t n : {std::size_t(100000), std::size_t(1000000)}) {
    if (n > max) continue;
    double oneRank = 0.0;
    for (const auto& r : rows)
      if (r.transport == "tcp" && r.vertices == n) oneRank = r.coupler;
    rows.push_back({"2ranks-gather-tcp", n, oneRank, bench::timeTwoRanks(n, repeatFor(n), true)});
    rows.push_back({"2ranks-each-tcp", n, oneRank, bench::timeTwoRanks(n, repeatFor(n), false)});
  }
}

/// The table on stdout and, with a path, as CSV.
void report(const std::vector<Row>& rows, const std::string& csvPath) {
  std::printf("%-18s %9s %12s %12s %7s %12s\n", "transport", "vertices", "raw [s]", "coupler [s]",
              "ratio", "MB/s coupler");
  std::ofstream csv;
  if (!csvPath.empty()) {
    csv.open(csvPath);
    csv << "transport,vertices,raw_s,coupler_s,ratio\n";
  }
  for (const auto& r : rows) {
    const double ratio = r.raw > 0 ? r.coupler / r.raw : 0.0;
    const double mbps = r.coupler > 0 ? 2.0 * 24.0 * static_cast<double>(r.vertices) / r.coupler / 1e6 : 0.0;
    std::printf("%-18s %9zu %12.4g %12.4g %7.2f %12.1f\n", r.transport.c_str(), r.vertices, r.raw,
                r.coupler, ratio, mbps);
    if (csv) csv << r.transport << ',' << r.vertices << ',' << r.raw << ',' << r.coupler << ',' << ratio << '\n';
  }
}

} // namespace

int main(int argc, char** argv) {
  std::string csvPath, worker;
  std::size_t max = 1000000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--csv") csvPath = argv[i + 1];
    else if (key == "--max") max = std::stoul(argv[i + 1]);
    else if (key == "--mpi-worker") worker = argv[i + 1];
  }
  transport::keepFreedMemory(); // as the coupler and the adapter do
  if (!worker.empty()) return mpiWorker(worker, max);
  if (::geteuid() == 0) { // Open MPI refuses root without these
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  }

  std::vector<Row> rows;
  for (const std::string kind : {"tcp", "unix"})
    for (std::size_t n : sizes(max)) {
      const bench::Timing t = bench::timeSocket(kind, n, repeatFor(n));
      rows.push_back({kind, n, t.raw, t.coupler});
    }
  addMpiRows(rows, max);
  addTwoRankRows(rows, max);
  const double reference = 0.21e-3; // reference library, solver dummies, per iteration
  for (const std::string listen : {"tcp", "unix", "mpi-port"})
    rows.push_back({"dummies-" + listen, 10, reference, dummiesPerIteration(listen)});
  report(rows, csvPath);
  return 0;
}
