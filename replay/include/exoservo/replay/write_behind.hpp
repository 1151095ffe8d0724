// Work handed to a thread of its own, the caller never waiting for it until the end: ReadAhead
// (read_ahead.hpp) the other way round. For replay (its log.csv printed while the loop runs, on the
// core the loop leaves free), never for the live loop: hand() takes a lock.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace exoservo::replay {

template <typename T>
class WriteBehind {
 public:
  /// Starts a thread that runs `consume(value)` on each value handed over, in order.
  explicit WriteBehind(std::function<void(T&)> consume)
      : consume_(std::move(consume)), thread_([this] { run(); }) {}
  /// Consumes what is still queued, then ends the thread; an error the consumer threw is dropped
  /// (finish() is what passes it on).
  ~WriteBehind() { stop(); }
  WriteBehind(const WriteBehind&) = delete;
  WriteBehind& operator=(const WriteBehind&) = delete;

  /// Queues `value` for the thread (the queue is unbounded: hand over blocks, not single rows).
  void hand(T&& value) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(std::move(value));
    }
    changed_.notify_one();
  }
  /// Waits until everything handed over has been consumed and the thread has ended; rethrows
  /// what `consume` threw. Nothing may be handed over after it.
  void finish() {
    stop();
    if (error_) {
      std::exception_ptr error = error_;
      error_ = nullptr;
      std::rethrow_exception(error);
    }
  }

 private:
  void stop() noexcept {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    changed_.notify_one();
    if (thread_.joinable()) {
      thread_.join();
    }
  }
  void run() {
    for (;;) {
      T value;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [this] { return !queue_.empty() || done_; });
        if (queue_.empty()) {
          return;  // done_ and nothing left
        }
        value = std::move(queue_.front());
        queue_.pop_front();
      }
      if (!error_) {
        try {
          consume_(value);
        } catch (...) {
          error_ = std::current_exception();  // read by finish() after the join
        }
      }
    }
  }

  std::function<void(T&)> consume_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<T> queue_;
  bool done_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace exoservo::replay
