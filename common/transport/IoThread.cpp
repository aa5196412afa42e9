#include "IoThread.hpp"

#include <boost/asio/post.hpp>

namespace systole::transport {

namespace {
/// The IoThread whose handlers this thread is running now, if any.
thread_local const IoThread* running = nullptr;

class RunningHere {
public:
  explicit RunningHere(const IoThread* io) : previous_(running) { running = io; }
  ~RunningHere() { running = previous_; }
  RunningHere(const RunningHere&) = delete;
  RunningHere& operator=(const RunningHere&) = delete;

private:
  const IoThread* previous_;
};
} // namespace

IoThread::IoThread(Inbox& inbox)
    : inbox_(inbox), work_(boost::asio::make_work_guard(io_)) {
  inbox_.setPump(this);
  thread_ = std::thread([this] { tickLoop(); });
}

IoThread::~IoThread() {
  {
    std::lock_guard lock(stopMutex_);
    stopping_ = true;
  }
  stopped_.notify_one();
  thread_.join();
  inbox_.setPump(nullptr);
  work_.reset();
  std::lock_guard turn(turn_);
  RunningHere here(this);
  io_.run_for(std::chrono::seconds(2)); // returns early once every channel has shut down
}

void IoThread::tickLoop() {
  std::unique_lock lock(stopMutex_);
  while (!stopped_.wait_for(lock, kTick, [this] { return stopping_; })) {
    std::unique_lock turn(turn_, std::try_to_lock);
    if (!turn) continue; // the application thread is running the handlers itself
    RunningHere here(this);
    io_.poll();
  }
}

void IoThread::runOne(Clock::time_point deadline, const std::function<bool()>& ready) {
  std::lock_guard turn(turn_);
  if (ready()) return; // the background thread delivered while this thread waited for its turn
  RunningHere here(this);
  io_.run_one_until(deadline);
}

void IoThread::runReady() {
  if (runningHere()) return; // inside a handler: the running loop picks the new work up
  std::unique_lock turn(turn_, std::try_to_lock);
  if (!turn) return; // another thread is running the handlers: it runs this one too
  RunningHere here(this);
  io_.poll();
}

bool IoThread::runHere(const std::function<void()>& work) {
  if (runningHere()) {
    work();
    return true;
  }
  std::unique_lock turn(turn_, std::try_to_lock);
  if (!turn) return false;
  RunningHere here(this);
  work();
  return true;
}

bool IoThread::runningHere() const { return running == this; }

void IoThread::wake() {
  boost::asio::post(io_, [] {});
}

} // namespace systole::transport
