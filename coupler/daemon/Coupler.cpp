#include "Coupler.hpp"

#include "ParticipantHub.hpp"
#include "coupler/io/IterationLog.hpp"
#include "coupler/io/TimingLog.hpp"
#include "coupler/io/WatchPoints.hpp"
#include "coupler/mapping/InterfaceOverlap.hpp"
#include "coupler/config/ChannelOptions.hpp"
#include "coupler/mapping/MappingFactory.hpp"
#include "coupler/scheme/CouplingScheme.hpp"
#include "common/Error.hpp"
#include "common/Log.hpp"
#include "common/transport/IoThread.hpp"
#include "common/transport/MpiPortChannel.hpp"
#include "common/transport/OmpiServer.hpp"
#include "common/transport/Address.hpp"
#include "common/transport/SocketChannel.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sys/stat.h>

namespace systole::daemon {

namespace fs = std::filesystem;

std::string addressFilePath(const config::Scene& scene) {
  return config::runDirectory(scene.output).addressFile();
}

namespace {

/// Progress and iteration outputs per window.
class Reporter : public scheme::WindowObserver {
public:
  Reporter(io::IterationLog& log, io::TimingLog& timing, io::WatchPoints& watch, long every)
      : log_(log), timing_(timing), watch_(watch), every_(every) {}
  void onWindow(const scheme::WindowReport& r) override {
    log_.write(r);
    timing_.write(r);
    if ((r.window + 1) % every_ == 0 || r.window + 1 == r.windows) watch_.write(r.window, r.time);
    totalIterations += r.iterations;
    // Machine-readable for the launcher; stdout carries nothing else.
    std::printf("@systole progress window=%ld windows=%ld time=%.9g iterations=%ld converged=%d\n",
                r.window + 1, r.windows, r.time, r.iterations, r.converged ? 1 : 0);
    // A flush wakes the launcher; on sub-millisecond windows that cost more than the window
    // itself (bench/transport, dummies). So at most kFlushEvery apart: a line waits at most
    // until the first window that ends after that, or the end of the run.
    const auto now = std::chrono::steady_clock::now();
    if (now - lastFlush_ >= kFlushEvery || r.window + 1 == r.windows) {
      std::fflush(stdout);
      lastFlush_ = now;
    }
    log::debug("window ", r.window + 1, "/", r.windows, ": ", r.iterations, " iterations");
  }
  long totalIterations = 0;

private:
  static constexpr std::chrono::milliseconds kFlushEvery{100};
  io::IterationLog& log_;
  io::TimingLog& timing_;
  io::WatchPoints& watch_;
  long every_;
  std::chrono::steady_clock::time_point lastFlush_{};
};

/// The totals of timing.csv for the launcher's summary (see launcher/ProgressParser.hpp).
void printTiming(const io::TimingLog& timing) {
  const scheme::WindowTiming& t = timing.totals();
  std::printf("@systole timing windows=%ld wall=%.6g", timing.windows(), timing.wallSeconds());
  for (std::size_t i = 0; i < timing.participants().size(); ++i)
    std::printf(" solve.%s=%.6g", timing.participants()[i].c_str(), t.solveSeconds[i]);
  std::printf(" mapping=%.6g acceleration=%.6g convergence=%.6g waiting=%.6g overlapping=%d\n", t.mappingSeconds,
              t.accelerationSeconds, t.convergenceSeconds, t.waitingSeconds, timing.overlapping() ? 1 : 0);
}

/// Removes the address file however the run ends, so no participant connects to a dead run.
struct AddressFile {
  std::string path;
  ~AddressFile() {
    std::error_code ignored;
    if (!path.empty()) fs::remove(path, ignored);
  }
};

std::vector<scheme::CouplingData> buildData(const config::Scene& scene, ParticipantHub& hub) {
  std::vector<scheme::CouplingData> data;
  for (const auto& e : scene.coupling.exchanges) {
    scheme::CouplingData d;
    d.settings = e;
    d.source = &hub.mesh(e.fromMesh);
    d.target = &hub.mesh(e.toMesh);
    d.mapping = mapping::makeMapping(e.mapping, e.mappingSettings);
    if (e.convert == config::DataConversion::PressureToForce)
      d.toForce = std::make_unique<mapping::PressureToForce>(*d.source);
    if (e.checkOverlap) // before any mapping is computed on meshes that do not meet
      mapping::checkOverlap(*d.source, *d.target, e.overlapTolerance,
                            scene.file + ":" + std::to_string(e.line) + ": exchange of " + e.data);
    d.mapping->compute(*d.source, *d.target);
    d.allocate();
    if (e.initialize) {
      const protocol::DataBlock* initial = nullptr;
      for (const auto& b : hub.initialData(e.from))
        if (b.data == e.data && b.mesh == e.fromMesh) initial = &b;
      if (!initial)
        throw PeerError("participant '" + e.from + "' did not write initial " + e.data +
                        " on mesh " + e.fromMesh + " before initialize() (the scene marks it " +
                        "`initialize: true`)");
      d.acceptFromWriter(*initial, -1);
      d.sent = d.output;
      d.previousOutput = d.output;
    }
    data.push_back(std::move(d));
  }
  return data;
}

} // namespace

Coupler::Coupler(const config::Scene& scene, std::string token)
    : scene_(scene), token_(std::move(token)) {}

int Coupler::run() {
  const auto start = std::chrono::steady_clock::now();
  const runtime::RunDirectory run = config::runDirectory(scene_.output);
  fs::create_directories(run.internalDirectory());

  transport::Inbox inbox; // before the IoThread, which delivers into it until it is gone
  std::optional<transport::IoThread> socketIo; // tcp and unix
  const transport::ChannelOptions options = config::channelOptions(scene_.coupler);
  // mpi-port: the rendezvous server first (MPI_Init reads its URI), then the port.
  std::optional<transport::OmpiServer> ompiServer;
  std::unique_ptr<transport::Listener> listenerPtr;
  if (scene_.coupler.listen == "mpi-port") {
    int ranks = 0;
    for (const auto& [name, p] : scene_.participants) ranks += p.ranks;
    if (!std::getenv("OMPI_MCA_pmix_server_uri")) {
      const std::string uri = run.ompiServerUriFile();
      ompiServer.emplace(uri, run.ompiServerLogFile(), 10.0);
      transport::useOmpiServer(uri);
    }
    listenerPtr = std::make_unique<transport::MpiPortListener>(inbox, options, ranks);
  } else {
    // unix: a socket file beside the address file, which only processes of this host can reach.
    const std::string address = scene_.coupler.listen == "unix"
                                    ? transport::UnixAddress{run.socketFile()}.toString()
                                    : scene_.coupler.listen;
    socketIo.emplace(inbox);
    listenerPtr = std::make_unique<transport::SocketListener>(socketIo->context(), address, inbox, options);
  }
  transport::Listener& listener = *listenerPtr;

  AddressFile addressFile;
  {
    const std::string path = addressFilePath(scene_);
    const std::string tmp = path + ".tmp";
    {
      std::ofstream out(tmp);
      out << listener.address() << ' ' << token_ << '\n';
      if (!out) throw Error("cannot write " + tmp);
    }
    ::chmod(tmp.c_str(), S_IRUSR | S_IWUSR); // the token is a secret of this user's run
    fs::rename(tmp, path); // atomic: a participant never reads half a file
    addressFile.path = path;
  }
  std::printf("@systole listening %s\n", listener.address().c_str());
  std::fflush(stdout);
  log::info("scene '", scene_.name, "': listening on ", listener.address(), ", waiting for ",
            scene_.participants.size(), " participants");

  ParticipantHub hub(scene_, token_, inbox, &listener);
  try {
    hub.gather(scene_.coupler.connectTimeout);
    couple(hub, run.path(), start);
    listener.stop();
    return 0;
  } catch (const Error& e) {
    log::error(e.what());
    hub.abortAll(std::string("coupler stopped the run: ") + e.what());
    listener.stop();
    // Let the Abort frames leave before the io thread stops.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    return 1;
  }
}

void Coupler::couple(ParticipantHub& hub, const std::string& outDir,
                     std::chrono::steady_clock::time_point start) {
  auto data = buildData(scene_, hub);
  std::map<std::string, const mesh::Mesh*> meshes;
  for (const auto& [name, p] : scene_.participants)
    for (const auto& m : p.meshes) meshes[m] = &hub.mesh(m);
  io::IterationLog iterations(outDir + "/iterations.csv");
  io::TimingLog timing(outDir + "/timing.csv", !config::isSerial(scene_.coupling.scheme));
  io::WatchPoints watch(scene_.output, outDir, data, meshes);
  Reporter reporter(iterations, timing, watch, scene_.output.every);
  const long unconverged = scheme::makeScheme(scene_, data, hub, reporter)->run();
  hub.finish(scene_.coupler.peerTimeout);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  printTiming(timing);
  std::printf("@systole summary windows=%ld iterations=%ld unconverged=%ld wall=%.3f\n",
              scene_.time.windows, reporter.totalIterations, unconverged, wall);
  std::fflush(stdout);
  log::info("done: ", scene_.time.windows, " windows, ", reporter.totalIterations,
            " iterations (", static_cast<double>(reporter.totalIterations) / scene_.time.windows,
            " per window), ", unconverged, " unconverged, ", wall, " s; outputs in ", outDir);
  log::info(timing.split());
}

} // namespace systole::daemon
