#pragma once
// What an Inbox waits through when the thread that waits can produce its events itself by running
// the I/O handlers (TCP, see IoThread). A frame then costs one wake-up, the socket's, instead of
// two: the I/O thread's and then the waiting thread's, measured as most of the 0.2-0.3 ms of a
// coupling iteration of the solver dummies (bench/transport).
#include <chrono>
#include <functional>

namespace systole::transport {

class EventPump {
public:
  using Clock = std::chrono::steady_clock;

  virtual ~EventPump() = default;
  /// Runs handlers on the calling thread until one ran or `deadline` passed; returns at once if
  /// `ready()` holds when the calling thread gets its turn (another thread may be running them).
  virtual void runOne(Clock::time_point deadline, const std::function<bool()>& ready) = 0;
  /// Runs the handlers that are ready without blocking, unless another thread is running them:
  /// a send is then written by the sending thread at once, not by the next wait or tick.
  virtual void runReady() = 0;
  /// Runs `work` on the calling thread as one of the handlers, if no other thread is running
  /// them (or this one is); false, with `work` not run, if another thread is.
  virtual bool runHere(const std::function<void()>& work) = 0;
  /// True on a thread that is running this pump's handlers right now.
  virtual bool runningHere() const = 0;
  /// Makes a runOne() in progress on another thread return (an event arrived from elsewhere).
  virtual void wake() = 0;
};

} // namespace systole::transport
