#include "kinect_source.hpp"

#include "exoservo/core/error.hpp"

#if defined(EXOSERVO_HAVE_FREENECT)
#include <libfreenect.h>
#include <libfreenect_sync.h>

#include <chrono>
#include <cstring>
#endif

namespace exoservo::vision {

#if defined(EXOSERVO_HAVE_FREENECT)
namespace {

// RGB 640×480 and depth registered to it (FREENECT_DEPTH_REGISTERED, millimetres).
class KinectSource final : public FrameSource {
 public:
  explicit KinectSource(int index) : index_(index) {
    freenect_context* ctx = nullptr;
    int devices = 0;
    if (freenect_init(&ctx, nullptr) >= 0) {
      freenect_select_subdevices(ctx, FREENECT_DEVICE_CAMERA);
      devices = freenect_num_devices(ctx);
      freenect_shutdown(ctx);
    }
    if (devices <= index_) {
      throw InputError("kinect:" + std::to_string(index_) + ": no Kinect v1 attached (libfreenect sees " +
                       std::to_string(devices) + " device(s))");
    }
    start_ = std::chrono::steady_clock::now();
  }
  ~KinectSource() override { freenect_sync_stop(); }

  std::optional<Frame> next() override {
    void* rgb = nullptr;
    void* depth = nullptr;
    std::uint32_t ts = 0;
    if (freenect_sync_get_video(&rgb, &ts, index_, FREENECT_VIDEO_RGB) != 0) {
      throw InputError("kinect:" + std::to_string(index_) + ": the device stopped delivering video");
    }
    Frame f;
    f.t_capture = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    f.sequence = sequence_++;
    f.image.width = 640;
    f.image.height = 480;
    f.image.channels = 3;
    f.image.data.resize(640 * 480 * 3);
    const auto* src = static_cast<const std::uint8_t*>(rgb);
    for (std::size_t i = 0; i < 640 * 480; ++i) {  // libfreenect gives RGB; Image is BGR
      f.image.data[3 * i] = src[3 * i + 2];
      f.image.data[3 * i + 1] = src[3 * i + 1];
      f.image.data[3 * i + 2] = src[3 * i];
    }
    if (freenect_sync_get_depth(&depth, &ts, index_, FREENECT_DEPTH_REGISTERED) == 0) {
      f.depth.width = 640;
      f.depth.height = 480;
      f.depth.data.resize(640 * 480);
      std::memcpy(f.depth.data.data(), depth, f.depth.data.size() * sizeof(std::uint16_t));
    }
    return f;
  }

  std::string describe() const override { return "Kinect v1 #" + std::to_string(index_) + " (libfreenect)"; }
  bool live() const noexcept override { return true; }

 private:
  int index_;
  std::uint64_t sequence_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

bool kinect_supported() noexcept { return true; }
std::unique_ptr<FrameSource> open_kinect(int index) { return std::make_unique<KinectSource>(index); }

#else

bool kinect_supported() noexcept { return false; }
std::unique_ptr<FrameSource> open_kinect(int index) {
  throw InputError("kinect:" + std::to_string(index) + ": this build has no Kinect support (libfreenect not found)");
}

#endif

}  // namespace exoservo::vision
