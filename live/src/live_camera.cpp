#include "exoservo/live/live_camera.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "exoservo/core/error.hpp"

namespace exoservo::live {

struct LiveCamera::Impl {
  Impl(std::unique_ptr<vision::FrameSource> s, LiveCameraConfig c, core::MeasurementMailbox& m)
      : source(std::move(s)), config(std::move(c)), tracker(config.intrinsics, config.bundle, config.detector), mailbox(m) {}

  // A recording (a file or folder) is not read before the session, and each of its frames is
  // released at its own time from the session's start, as the camera that recorded it gave it.
  // False when stopping.
  bool pace(std::optional<vision::Frame>& frame) {
    const core::Clock* c = clock.load(std::memory_order_acquire);
    while (c == nullptr && !stopping.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      c = clock.load(std::memory_order_acquire);
    }
    if (!frame) {
      return !stopping.load();
    }
    if (!recording_start) {
      recording_start = frame->t_capture;
    }
    const double due = frame->t_capture - *recording_start;
    while (c != nullptr && c->now() < due && !stopping.load()) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    return !stopping.load();
  }

  // The capture thread: read, stamp, hand over the newest frame.
  void capture_loop() {
    const bool live = source->live();
    for (;;) {
      std::optional<vision::Frame> frame;
      std::string failure;
      if (!live && !pace(first)) {
        return;
      }
      if (first) {
        frame = std::move(first);  // the frame the constructor checked, a recording's first
        first.reset();
      } else {
        try {
          frame = source->next();
        } catch (const std::exception& e) {
          failure = e.what();  // a corrupt frame ends the camera, never reaches the tracker
        }
        if (!live && !pace(frame)) {
          return;
        }
      }
      const core::Clock* c = clock.load(std::memory_order_acquire);
      if (stopping.load()) {
        return;
      }
      if (!frame) {
        const std::lock_guard lock(mutex);
        if (c != nullptr) {
          figures.ended = failure.empty() ? "the source ended" : failure;
        }
        source_ended = true;
        ready.notify_one();
        return;
      }
      if (c == nullptr) {
        before_start.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      frame->t_capture = live ? c->now() - config.latency_s : frame->t_capture - *recording_start;
      if (sink) {
        sink(*frame);
      }
      const std::lock_guard lock(mutex);
      if (newest) {
        ++figures.skipped;
      }
      newest = std::move(frame);
      ++figures.frames;
      frames_read.store(figures.frames, std::memory_order_relaxed);
      if (figures.frames == 1) figures.first_s = newest->t_capture;
      figures.last_s = newest->t_capture;
      ready.notify_one();
    }
  }

  // The tracker thread: the newest frame, the loop's prediction as prior, into the mailbox.
  void track_loop() {
    for (;;) {
      vision::Frame frame;
      {
        std::unique_lock lock(mutex);
        ready.wait(lock, [&] { return stopping.load() || newest.has_value() || source_ended; });
        if (stopping.load() || !newest) {
          return;  // stopping, or the source has ended and nothing is left
        }
        frame = std::move(*newest);
        newest.reset();
      }
      const core::Clock* c = clock.load(std::memory_order_acquire);
      core::PoseMeasurement m = tracker.track(frame, core::fresh_prior(mailbox.prior(), c->now()));
      m.t_capture = frame.t_capture;
      mailbox.post(m);
      const double delay_ms = (c->now() - frame.t_capture) * 1000.0;
      const std::lock_guard lock(mutex);
      ++figures.measured;
      figures.detections += m.valid() ? 1 : 0;
      ++figures.status_counts[static_cast<std::size_t>(m.status)];
      figures.delay_ms.push_back(delay_ms);
    }
  }

  std::unique_ptr<vision::FrameSource> source;
  LiveCameraConfig config;
  vision::TagTracker tracker;
  core::MeasurementMailbox& mailbox;
  std::function<void(const vision::Frame&)> sink;
  std::atomic<const core::Clock*> clock{nullptr};
  std::atomic<bool> stopping{false};
  std::atomic<std::uint64_t> before_start{0};
  std::atomic<std::uint64_t> frames_read{0};
  std::mutex mutex;
  std::condition_variable ready;
  std::optional<vision::Frame> newest;
  std::optional<vision::Frame> first;        // a recording's first frame, read by the constructor
  std::optional<double> recording_start;     // a recording's first timestamp
  bool source_ended = false;
  LiveCameraCounts figures;
  std::thread capture;
  std::thread track;
};

LiveCamera::LiveCamera(std::unique_ptr<vision::FrameSource> source, const std::string& describe,
                       LiveCameraConfig config, core::MeasurementMailbox& mailbox) {
  const vision::CameraModel& lens = config.intrinsics;
  std::optional<vision::Frame> first = source->next();  // throws InputError on a source that gives nothing
  if (!first) {
    throw InputError("--camera " + describe + ": the source gave no frame");
  }
  if (first->image.width != lens.width || first->image.height != lens.height) {
    throw InputError("--camera " + describe + ": its frames are " + std::to_string(first->image.width) + "×" +
                     std::to_string(first->image.height) + ", the intrinsics are for a " + std::to_string(lens.width) +
                     "×" + std::to_string(lens.height) + " camera");
  }
  const bool live = source->live();
  impl_ = std::make_unique<Impl>(std::move(source), std::move(config), mailbox);
  if (!live) {
    impl_->first = std::move(first);
  }
  impl_->capture = std::thread([this] { impl_->capture_loop(); });
  impl_->track = std::thread([this] { impl_->track_loop(); });
}

LiveCamera::~LiveCamera() { stop(); }

void LiveCamera::begin(const core::Clock& clock) noexcept { impl_->clock.store(&clock, std::memory_order_release); }

void LiveCamera::set_frame_sink(std::function<void(const vision::Frame&)> sink) { impl_->sink = std::move(sink); }

std::uint64_t LiveCamera::frames() const noexcept { return impl_->frames_read.load(std::memory_order_relaxed); }

void LiveCamera::stop() {
  if (!impl_ || !impl_->capture.joinable()) {
    return;
  }
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->stopping.store(true);
  }
  impl_->ready.notify_all();
  impl_->capture.join();
  impl_->track.join();
  impl_->figures.before_start = impl_->before_start.load();
}

const LiveCameraCounts& LiveCamera::counts() const noexcept { return impl_->figures; }

}  // namespace exoservo::live
