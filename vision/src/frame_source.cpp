#include "exoservo/vision/frame_source.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <vector>

#include "exoservo/core/error.hpp"
#include "kinect_source.hpp"
#include "opencv_conversions.hpp"

namespace exoservo::vision {
namespace {

namespace fs = std::filesystem;

bool is_image_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm", ".tif", ".tiff", ".webp"}) {
    if (ext == e) {
      return true;
    }
  }
  return false;
}

// Name order as a person reads it: runs of digits compare as numbers, so frame2.png comes before
// frame10.png, and the <ns>.png of a dataset's cam0/data/ come in time order.
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db) {
      std::size_t ie = i;
      std::size_t je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie])) != 0) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je])) != 0) ++je;
      // Compare the runs without their leading zeros: the longer is larger, else digit by digit.
      std::size_t is = i;
      std::size_t js = j;
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      if (ie - is != je - js) {
        return ie - is < je - js;
      }
      const int c = a.compare(is, ie - is, b, js, je - js);
      if (c != 0) {
        return c < 0;
      }
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) {
        return a[i] < b[j];
      }
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

class FolderSource final : public FrameSource {
 public:
  FolderSource(const std::string& dir, double rate_hz) : dir_(dir), rate_hz_(rate_hz) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.is_regular_file() && is_image_file(entry.path())) {
        files_.push_back(entry.path());
      }
    }
    std::sort(files_.begin(), files_.end(), [](const fs::path& a, const fs::path& b) {
      const std::string na = a.filename().string();
      const std::string nb = b.filename().string();
      return natural_less(na, nb) || (!natural_less(nb, na) && na < nb);  // "01" and "1": a total order
    });
    if (files_.empty()) {
      throw InputError(dir + ": the folder holds no images (png, jpg, bmp, pgm, ppm, tif, webp)");
    }
    const fs::path csv = fs::path(dir) / "timestamps.csv";
    if (fs::exists(csv)) {
      read_timestamps(csv.string());
    }
  }

  std::optional<Frame> next() override {
    if (index_ >= files_.size()) {
      return std::nullopt;
    }
    const fs::path& file = files_[index_];
    Frame f;
    f.image = load_image(file.string());
    f.sequence = index_;
    const auto stamp = timestamps_.find(file.filename().string());
    if (!timestamps_.empty() && stamp == timestamps_.end()) {
      throw InputError((fs::path(dir_) / "timestamps.csv").string() + ": no timestamp for " + file.filename().string());
    }
    f.t_capture = stamp != timestamps_.end() ? stamp->second : static_cast<double>(index_) / rate_hz_;
    ++index_;
    return f;
  }

  std::string describe() const override {
    return "folder " + dir_ + " (" + std::to_string(files_.size()) + " images" +
           (timestamps_.empty() ? ", " + std::to_string(rate_hz_) + " Hz)" : ", timestamps.csv)");
  }

 private:
  void read_timestamps(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.empty() || (number == 1 && line.rfind("file", 0) == 0)) {
        continue;  // header
      }
      const std::size_t comma = line.find(',');
      char* end = nullptr;
      const std::string value = comma == std::string::npos ? "" : line.substr(comma + 1);
      const double t = std::strtod(value.c_str(), &end);
      if (comma == std::string::npos || value.empty() || end == value.c_str() || *end != '\0' || !std::isfinite(t)) {
        throw InputError(path + ":" + std::to_string(number) + ": expected 'file,t_s', got '" + line + "'");
      }
      timestamps_[line.substr(0, comma)] = t;
    }
  }

  std::string dir_;
  double rate_hz_;
  std::vector<fs::path> files_;
  std::map<std::string, double> timestamps_;
  std::size_t index_ = 0;
};

class VideoSource final : public FrameSource {
 public:
  VideoSource(const std::string& spec, const std::string& target, bool is_device, int index)
      : spec_(spec), is_device_(is_device) {
    // A network stream through FFmpeg with timeouts: a camera or server that stops sending must
    // end the stream (read() fails, next() returns nullopt), not block its reader for FFmpeg's
    // default of 30 s.
    const bool network = target.find("://") != std::string::npos;
    const bool opened =
        is_device && index >= 0 ? capture_.open(index, cv::CAP_ANY)
        : network ? capture_.open(target, cv::CAP_FFMPEG,
                                  {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, kOpenTimeoutMs, cv::CAP_PROP_READ_TIMEOUT_MSEC,
                                   kReadTimeoutMs})
                  : capture_.open(target, cv::CAP_ANY);
    if (!opened || !capture_.isOpened()) {
      throw InputError(spec + ": cannot open it as a camera, video file or stream" +
                       (is_device ? " (is the device attached, and readable by this user?)" : ""));
    }
    start_ = std::chrono::steady_clock::now();
  }

  std::optional<Frame> next() override {
    cv::Mat mat;
    if (!capture_.read(mat) || mat.empty()) {
      if (sequence_ == 0) {
        throw InputError(spec_ + ": no frame could be read (empty or corrupt video?)");
      }
      return std::nullopt;
    }
    Frame f;
    f.image = from_mat(mat);
    f.sequence = sequence_++;
    // Devices and streams: the time the frame was handed over; files: their own clock.
    f.t_capture = is_device_ ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()
                             : capture_.get(cv::CAP_PROP_POS_MSEC) / 1000.0;
    return f;
  }

  std::string describe() const override { return "video " + spec_; }
  bool live() const noexcept override { return is_device_; }

 private:
  static constexpr int kOpenTimeoutMs = 5000;
  static constexpr int kReadTimeoutMs = 1000;
  std::string spec_;
  bool is_device_;
  cv::VideoCapture capture_;
  std::uint64_t sequence_ = 0;
  std::chrono::steady_clock::time_point start_;
};

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

}  // namespace

std::unique_ptr<FrameSource> open_frame_source(const std::string& spec, double rate_hz) {
  if (!(rate_hz > 0.0)) {
    throw InputError("frame rate must be positive");
  }
  if (spec == "kinect" || spec.rfind("kinect:", 0) == 0) {
    const std::string index = spec == "kinect" ? "0" : spec.substr(7);
    if (!all_digits(index)) {
      throw InputError(spec + ": expected kinect or kinect:N");
    }
    return open_kinect(std::stoi(index));
  }
  if (spec.rfind("v4l2:", 0) == 0) {
    return std::make_unique<VideoSource>(spec, spec.substr(5), true, -1);
  }
  if (all_digits(spec)) {
    return std::make_unique<VideoSource>(spec, spec, true, std::stoi(spec));
  }
  if (spec.find("://") != std::string::npos) {
    return std::make_unique<VideoSource>(spec, spec, true, -1);
  }
  const std::string path = spec.rfind("file:", 0) == 0 ? spec.substr(5) : spec;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    return std::make_unique<FolderSource>(path, rate_hz);
  }
  if (!fs::exists(path, ec)) {
    throw InputError(path + ": no such file or folder");
  }
  if (is_image_file(path)) {
    // A single image is a folder of one.
    struct SingleImage final : public FrameSource {
      explicit SingleImage(std::string p) : path(std::move(p)) {}
      std::optional<Frame> next() override {
        if (done) {
          return std::nullopt;
        }
        done = true;
        Frame f;
        f.image = load_image(path);
        return f;
      }
      std::string describe() const override { return "image " + path; }
      std::string path;
      bool done = false;
    };
    return std::make_unique<SingleImage>(path);
  }
  return std::make_unique<VideoSource>(spec, path, false, -1);
}

}  // namespace exoservo::vision
