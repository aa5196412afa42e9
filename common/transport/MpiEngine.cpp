#include "MpiEngine.hpp"

#include "MpiPortChannel.hpp"
#include "../Error.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <future>
#include <unistd.h>

namespace systole::transport {

namespace {
std::atomic<MpiEngine*> current{nullptr};
std::mutex creation;
} // namespace

std::string mpiErrorText(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  if (MPI_Error_string(code, text, &length) != MPI_SUCCESS) return "MPI error " + std::to_string(code);
  return std::string(text, static_cast<std::size_t>(length));
}

MpiEngine& MpiEngine::instance() {
  std::lock_guard lock(creation);
  if (!current) current = new MpiEngine(); // lives until shutdown(): the progress thread uses it
  return *current;
}

bool MpiEngine::active() { return current.load() != nullptr; }

MpiEngine::MpiEngine() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  int provided = MPI_THREAD_SINGLE;
  if (!initialized) {
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided) != MPI_SUCCESS)
      throw Error("mpi-port transport: MPI_Init_thread failed");
    ownsMpi_ = true;
  } else {
    MPI_Query_thread(&provided);
  }
  if (provided < MPI_THREAD_MULTIPLE)
    throw Error("mpi-port transport needs MPI_THREAD_MULTIPLE, but MPI was initialised with level " +
                std::to_string(provided) + "; initialise MPI with MPI_Init_thread(..., "
                "MPI_THREAD_MULTIPLE, ...) or use coupler.listen: tcp://...");
  // Errors on connect/accept come back as codes on MPI_COMM_SELF instead of aborting the process.
  MPI_Comm_set_errhandler(MPI_COMM_SELF, MPI_ERRORS_RETURN);
  thread_ = std::thread([this] { run(); });
}

MpiEngine::~MpiEngine() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void MpiEngine::keep(void* intercomm) {
  std::lock_guard lock(mutex_);
  intercomms_.push_back(intercomm);
}

void MpiEngine::add(std::shared_ptr<MpiPortChannel> channel) {
  std::lock_guard lock(mutex_);
  incoming_.push_back(std::move(channel));
}

void MpiEngine::run() {
  using Clock = std::chrono::steady_clock;
  std::vector<std::shared_ptr<MpiPortChannel>> channels;
  auto lastBusy = Clock::now();
  while (!stop_) {
    {
      std::lock_guard lock(mutex_);
      for (auto& c : incoming_) channels.push_back(std::move(c));
      incoming_.clear();
    }
    bool busy = false;
    for (auto& c : channels) busy = c->progress() || busy;
    std::erase_if(channels, [](const auto& c) { return c->done(); });
    const auto now = Clock::now();
    if (busy) lastBusy = now;
    // Spin briefly after traffic (a coupling exchange is a burst of request and answer), then
    // poll gently so an idle run does not burn a core that a solver needs.
    if (now - lastBusy < std::chrono::milliseconds(2)) std::this_thread::yield();
    else std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  // Let closing channels send their last frames (a Goodbye, an Abort) for up to 2 s, as on TCP.
  const auto deadline = Clock::now() + std::chrono::seconds(2);
  {
    std::lock_guard lock(mutex_);
    for (auto& c : incoming_) channels.push_back(std::move(c));
    incoming_.clear();
  }
  while (!channels.empty() && Clock::now() < deadline) {
    for (auto& c : channels) c->progress();
    std::erase_if(channels, [](const auto& c) { return c->done() || !c->closing(); });
    std::this_thread::yield();
  }
}

void MpiEngine::shutdown(int exitCode) {
  MpiEngine* engine = current.exchange(nullptr);
  if (!engine) return;
  const bool stuck = engine->stuck_;
  const bool owns = engine->ownsMpi_;
  std::vector<MPI_Comm> intercomms;
  for (void* c : engine->intercomms_) intercomms.push_back(*static_cast<MPI_Comm*>(c));
  for (void* c : engine->intercomms_) delete static_cast<MPI_Comm*>(c);
  delete engine; // joins the progress thread
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!owns || finalized) return;
  // After a failure a peer may be dead or an accept/connect still blocked: MPI_Finalize would
  // wait for them. The process is ending with an error anyway; leave MPI to the exit.
  if (exitCode != 0 || stuck) return;
  std::fflush(stdout);
  std::fflush(stderr);
  auto done = std::make_shared<std::promise<void>>();
  auto finished = done->get_future();
  std::thread watchdog([finished = std::move(finished), exitCode]() mutable {
    if (finished.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
      std::fprintf(stderr, "MPI_Finalize did not return within 5 s (a peer vanished); exiting\n");
      std::fflush(stderr);
      ::_exit(exitCode == 0 ? 1 : exitCode);
    }
  });
  if (exitCode == 0)
    for (MPI_Comm& c : intercomms) MPI_Comm_disconnect(&c);
  MPI_Finalize();
  done->set_value();
  watchdog.join();
}

} // namespace systole::transport
