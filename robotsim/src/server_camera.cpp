#include "exoservo/robotsim/server_camera.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "exoservo/kinematics/forward_kinematics.hpp"
#include "exoservo/robotsim/mjpeg_stream.hpp"

namespace exoservo::robotsim {

struct ServerCamera::Impl {
  explicit Impl(ServerCameraConfig c)
      : config(std::move(c)),
        camera(config.camera, config.bundle, config.simulated, config.seed ^ 0x5e7ca3ULL),
        stream(config.host, config.port),
        period(1.0 / config.camera.rate_hz) {}

  void render_loop() {
    kinematics::Frames frames;
    for (;;) {
      double t = 0.0;
      core::Vector7 q;
      {
        std::unique_lock lock(mutex);
        exposed_cv.wait(lock, [&] { return stopping || pending; });
        if (stopping) {
          return;
        }
        pending = false;
        t = pending_t;
        q = pending_q;
        busy = true;
      }
      const auto start = std::chrono::steady_clock::now();
      kinematics::forward_kinematics(config.true_model, q, frames);
      const core::Isometry3 T_cam_ee = config.T_base_cam.inverse() * frames.T_base_tool;
      if (const std::optional<vision::Frame> frame = camera.render(T_cam_ee, t)) {  // a drop sends nothing
        stream.publish(vision::encode_jpeg(frame->image, config.jpeg_quality));
      }
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      const std::lock_guard lock(mutex);
      busy = false;
      render_ms_max = std::max(render_ms_max, ms);
    }
  }

  ServerCameraConfig config;
  vision::SimulatedCamera camera;
  MjpegStream stream;
  double period;
  double next_exposure = 0.0;
  mutable std::mutex mutex;
  std::condition_variable exposed_cv;
  bool stopping = false;
  bool pending = false;
  bool busy = false;
  double pending_t = 0.0;
  core::Vector7 pending_q = core::Vector7::Zero();
  std::uint64_t exposed = 0;
  std::atomic<std::uint64_t> skipped{0};  // counted by the cycle, also when it cannot take the lock
  double render_ms_max = 0.0;
  std::thread thread;
};

ServerCamera::ServerCamera(ServerCameraConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {
  impl_->thread = std::thread([this] { impl_->render_loop(); });
}

ServerCamera::~ServerCamera() {
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->exposed_cv.notify_all();
  impl_->thread.join();
}

void ServerCamera::tick(double t, const core::Vector7& q_true) noexcept {
  Impl& impl = *impl_;
  if (t + 1e-12 < impl.next_exposure) {
    return;
  }
  impl.next_exposure += impl.period;
  if (impl.next_exposure <= t) {
    impl.next_exposure = t + impl.period;  // the cycle stalled: the camera's clock goes on from now
  }
  // try_lock: the cycle never waits for the render thread (which holds the lock only to swap).
  std::unique_lock lock(impl.mutex, std::try_to_lock);
  if (!lock.owns_lock() || impl.busy || impl.pending) {
    impl.skipped.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  ++impl.exposed;
  impl.pending = true;
  impl.pending_t = t;
  impl.pending_q = q_true;
  lock.unlock();
  impl.exposed_cv.notify_one();
}

std::string ServerCamera::url() const { return impl_->stream.url(); }

ServerCameraCounts ServerCamera::counts() const {
  const std::lock_guard lock(impl_->mutex);
  return {impl_->exposed, impl_->skipped.load(), impl_->stream.published(), impl_->stream.sent(), impl_->render_ms_max};
}

}  // namespace exoservo::robotsim
