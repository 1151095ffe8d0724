// Reading ahead on a thread of its own: a producer fills a bounded queue, the consumer takes from
// its front. For replay (images decoded, rows parsed ahead of the loop), never for the live loop:
// the consumer waits on a lock and a condition variable.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "exoservo/core/error.hpp"

namespace exoservo::replay {

template <typename T>
class ReadAhead {
 public:
  /// `push(value)` hands one value over, waiting while `capacity` are queued; false once the
  /// consumer has gone (the producer then returns).
  using Push = std::function<bool(T&&)>;

  /// Starts `produce(push)` on its own thread. An exception it throws reaches the consumer, as a
  /// DatasetError with its message, once everything produced before it has been taken.
  ReadAhead(std::size_t capacity, std::function<void(const Push&)> produce)
      : capacity_(capacity), thread_([this, produce = std::move(produce)] { run(produce); }) {}
  ~ReadAhead() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  ReadAhead(const ReadAhead&) = delete;
  ReadAhead& operator=(const ReadAhead&) = delete;

  /// The oldest value not taken yet, waiting for it; nullptr once the producer has finished.
  T* front() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !queue_.empty() || done_; });
    if (queue_.empty()) {
      if (!error_.empty()) {
        throw DatasetError(error_);
      }
      return nullptr;
    }
    return &queue_.front();  // a deque keeps it in place while the producer appends
  }
  /// Drops the front (after front() returned it).
  void pop() {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.pop_front();
    // A producer waits only on a full queue: it is woken once the queue is down to half, not at
    // every value taken (a wake-up is a system call and a context switch, and a replay without
    // images takes a value every few ticks).
    if (queue_.size() == capacity_ / 2) {
      changed_.notify_all();
    }
  }

 private:
  void run(const std::function<void(const Push&)>& produce) {
    const Push push = [this](T&& value) {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return queue_.size() < capacity_ || stop_; });
      if (stop_) {
        return false;
      }
      queue_.push_back(std::move(value));
      changed_.notify_all();
      return true;
    };
    try {
      produce(push);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
    changed_.notify_all();
  }

  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<T> queue_;
  bool done_ = false;
  bool stop_ = false;
  std::string error_;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace exoservo::replay
