#pragma once
// Thread-safe queue of transport events for one process. Transport threads push, the application
// thread pops with a deadline, so waiting for one peer never hides the death of another. With an
// EventPump (TCP: the IoThread), pop() runs the I/O handlers itself instead of sleeping until
// another thread hands it an event.
#include "Channel.hpp"
#include "EventPump.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <optional>

namespace systole::transport {

struct Event {
  enum class Kind {
    Connected, ///< a listener accepted `channel`
    Frame,     ///< `frame` arrived on `id`
    Closed,    ///< the peer closed the connection cleanly (between frames)
    Failed,    ///< the connection broke; `message` says why (protocol error, reset, timeout)
  };
  Kind kind = Kind::Frame;
  ChannelId id = 0;
  protocol::Frame frame;
  std::string message;
  std::shared_ptr<Channel> channel; ///< Connected only
};

class Inbox {
public:
  using Clock = std::chrono::steady_clock;

  /// Set by the pump itself (IoThread) for its lifetime; the Inbox must outlive it.
  void setPump(EventPump* pump) { pump_ = pump; }
  EventPump* pump() const { return pump_; }

  void push(Event event) {
    {
      std::lock_guard lock(mutex_);
      events_.push_back(std::move(event));
    }
    ready_.notify_one();
    // An event from a thread that is not running the pump (an MPI thread, a listener's) must end
    // a runOne() blocked in the pump.
    if (EventPump* pump = pump_; pump && !pump->runningHere()) pump->wake();
  }
  /// The oldest event, or nullopt once `deadline` passed with none.
  std::optional<Event> pop(Clock::time_point deadline) {
    if (EventPump* pump = pump_) return popPumping(*pump, deadline);
    std::unique_lock lock(mutex_);
    if (!ready_.wait_until(lock, deadline, [&] { return !events_.empty(); })) return std::nullopt;
    return take();
  }

private:
  /// mutex_ held, events_ not empty.
  Event take() {
    Event event = std::move(events_.front());
    events_.pop_front();
    return event;
  }
  std::optional<Event> popPumping(EventPump& pump, Clock::time_point deadline) {
    while (true) {
      {
        std::lock_guard lock(mutex_);
        if (!events_.empty()) return take();
      }
      if (Clock::now() >= deadline) return std::nullopt;
      pump.runOne(deadline, [this] {
        std::lock_guard lock(mutex_);
        return !events_.empty();
      });
    }
  }

  std::atomic<EventPump*> pump_{nullptr};
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Event> events_;
};

} // namespace systole::transport
