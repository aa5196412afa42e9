#pragma once
// The io_context of a process's TCP channels, and who runs its handlers. Only one thread at a
// time does (all channel state is touched by handlers only, so channels never race):
//  - the application thread, while it waits in its Inbox (as the Inbox's EventPump), so a frame
//    goes socket -> waiting thread with one wake-up; and when it sends (runHere), so the sending
//    thread writes the frame itself instead of waking another to do it;
//  - else a background thread, every kTick, runs whatever is ready without blocking (poll): the
//    heartbeats and the peer-timeout watchdog go on while the solver computes, and the rest of
//    a large frame leaves without waiting for the sender's next wait.
// The background thread never blocks inside the io_context, so the application thread takes the
// turn over without having to wake anyone.
#include "EventPump.hpp"
#include "Inbox.hpp"

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include <condition_variable>
#include <mutex>
#include <thread>

namespace systole::transport {

class IoThread : public EventPump {
public:
  static constexpr std::chrono::milliseconds kTick{10};

  /// `inbox`: where this context's channels deliver; waiting on it runs their handlers. It must
  /// outlive the IoThread.
  explicit IoThread(Inbox& inbox);
  /// Lets closing channels flush their last frames (an Abort, a Goodbye) for up to 2 s, then stops.
  ~IoThread() override;
  IoThread(const IoThread&) = delete;
  IoThread& operator=(const IoThread&) = delete;

  boost::asio::io_context& context() { return io_; }

  void runOne(Clock::time_point deadline, const std::function<bool()>& ready) override;
  void runReady() override;
  bool runHere(const std::function<void()>& work) override;
  bool runningHere() const override;
  void wake() override;

private:
  void tickLoop();

  Inbox& inbox_;
  boost::asio::io_context io_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;
  std::mutex turn_; ///< held by the thread running handlers
  std::mutex stopMutex_;
  std::condition_variable stopped_;
  bool stopping_ = false;
  std::thread thread_;
};

} // namespace systole::transport
