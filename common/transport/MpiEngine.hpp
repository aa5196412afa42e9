#pragma once
// Open MPI for the mpi-port transport: initialisation at MULTIPLE thread level, the one progress
// thread that drives every MpiPortChannel of the process, and a shutdown that cannot hang.
//
// Why a progress thread: MPI has no completion callbacks, and the Channel contract (events in an
// Inbox, asynchronous sends, heartbeats) needs someone to poll. Why MULTIPLE: MPI_Comm_accept and
// MPI_Comm_connect block, and cannot be cancelled, so they run on their own threads while the
// progress thread keeps the connected channels alive.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace systole::transport {

class MpiPortChannel;

class MpiEngine {
public:
  /// The process's engine; initialises MPI on first use if the program has not. Throws
  /// systole::Error when MPI was initialised below MPI_THREAD_MULTIPLE.
  static MpiEngine& instance();
  /// Hands a connected channel to the progress thread.
  void add(std::shared_ptr<MpiPortChannel> channel);
  /// Marks an MPI call that may never return (an accept or connect left behind): MPI_Finalize
  /// would then hang, so shutdown() skips it.
  void markStuck() { stuck_ = true; }
  /// An intercommunicator to disconnect at a clean shutdown. MPI_Comm_disconnect is collective
  /// with the other side, which does the same at its shutdown; without it, the job that finalises
  /// last complains about the one that left.
  void keep(void* intercomm);
  /// Stops the progress thread and, after a clean run (`exitCode` 0, nothing stuck), disconnects
  /// and finalises MPI if this engine initialised it. Bounded: when that does not return within
  /// 5 s, the process exits at once with code 1. After a failure MPI is not finalised (a dead peer
  /// or a blocked accept would make MPI_Finalize wait): the process just exits.
  static void shutdown(int exitCode);
  static bool active();

  ~MpiEngine();

private:
  MpiEngine();
  void run();

  std::mutex mutex_;
  std::vector<std::shared_ptr<MpiPortChannel>> incoming_;
  std::vector<void*> intercomms_; ///< MPI_Comm handles (void*: no mpi.h in this header)
  std::atomic<bool> stop_{false};
  std::atomic<bool> stuck_{false};
  bool ownsMpi_ = false;
  std::thread thread_;
};

/// MPI error code as text.
std::string mpiErrorText(int code);

} // namespace systole::transport
