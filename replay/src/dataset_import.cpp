#include "exoservo/replay/dataset_import.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <vector>

#include "exoservo/session/config_paths.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/core/version.hpp"
#include "exoservo/datasets/writer.hpp"
#include "exoservo/report/output_files.hpp"
#include "exoservo/vision/camera_file.hpp"
#include "exoservo/vision/frame_source.hpp"
#include "exoservo/vision/tag_bundle.hpp"
#include "exoservo/vision/tag_tracker.hpp"

namespace exoservo::replay {
namespace {

namespace fs = std::filesystem;

struct Stamp {
  std::int64_t t_ns = 0;
  std::string file;  ///< the second column, if any: the image it is for (in a folder)
  std::size_t line = 0;
};

// --timestamps: one capture time per frame, in frame order, nanoseconds in the first column (the
// `#timestamp [ns]` convention: an EuRoC cam0/data.csv reads as it is), the image's file name in
// an optional second; lines starting with '#' are comments; strictly increasing.
std::vector<Stamp> read_timestamps(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(path + ": cannot be read (--timestamps)");
  }
  std::vector<Stamp> out;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.empty() || line[0] == '#') {
      continue;
    }
    const std::size_t comma = line.find(',');
    const std::string_view field = std::string_view(line).substr(0, comma);
    std::int64_t t = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), t);
    if (field.empty() || ec != std::errc() || end != field.data() + field.size()) {
      throw InputError(path + " line " + std::to_string(n) + ", column 1: '" + std::string(field) +
                       "' is not a timestamp in integer nanoseconds");
    }
    if (!out.empty() && t <= out.back().t_ns) {
      throw InputError(path + " line " + std::to_string(n) + ", column 1: time does not increase (" +
                       std::to_string(t) + " ns after " + std::to_string(out.back().t_ns) + " ns)");
    }
    std::string file;
    if (comma != std::string::npos) {
      file = line.substr(comma + 1, line.find(',', comma + 1) - comma - 1);
    }
    out.push_back({t, file, n});
  }
  if (out.empty()) {
    throw InputError(path + ": no timestamps (--timestamps)");
  }
  return out;
}

// A folder's images as a CSV that names them lists them (the EuRoC convention: data.csv is the
// index): in its order, at its times; images it does not name are not read (a killed recording's
// half-written `.tmp.png`, say).
class IndexedImages final : public vision::FrameSource {
 public:
  IndexedImages(std::string folder, const std::vector<Stamp>& stamps, std::string csv)
      : folder_(std::move(folder)), stamps_(stamps), csv_(std::move(csv)) {}
  std::optional<vision::Frame> next() override {
    if (index_ >= stamps_.size()) {
      return std::nullopt;
    }
    const Stamp& s = stamps_[index_];
    const fs::path file = fs::path(folder_) / s.file;
    if (!fs::exists(file)) {
      throw InputError(fmt::format("{} line {}, column 2: '{}' is not in {}", csv_, s.line, s.file, folder_));
    }
    vision::Frame f;
    f.image = vision::load_image(file.string());
    f.t_capture = datasets::from_ns(s.t_ns);
    f.sequence = index_++;
    return f;
  }
  std::string describe() const override { return folder_ + " (as " + csv_ + " lists it)"; }

 private:
  std::string folder_;
  std::vector<Stamp> stamps_;
  std::string csv_;
  std::size_t index_ = 0;
};

// Removes what an import wrote but could not finish: bad input leaves nothing behind (a folder
// that existed, empty, stays, empty).
class CreatedDir {
 public:
  explicit CreatedDir(std::string dir) : dir_(std::move(dir)), existed_(fs::exists(dir_)) {}
  ~CreatedDir() {
    if (kept_) {
      return;
    }
    std::error_code ec;
    if (!existed_) {
      fs::remove_all(dir_, ec);
      return;
    }
    for (const auto& entry : fs::directory_iterator(dir_, ec)) {
      fs::remove_all(entry.path(), ec);
    }
  }
  CreatedDir(const CreatedDir&) = delete;
  CreatedDir& operator=(const CreatedDir&) = delete;
  void keep() noexcept { kept_ = true; }

 private:
  std::string dir_;
  bool existed_;
  bool kept_ = false;
};

}  // namespace

std::string run_import(const ImportRequest& request) {
  // Everything checked before the dataset is created.
  if (!fs::exists(request.input)) {
    throw InputError(request.input + ": no such folder or video file");
  }
  const bool folder = fs::is_directory(request.input);
  if (!(request.fps >= 0.0 && request.fps < 1e6) || (request.fps > 0.0 && !request.timestamps.empty())) {
    throw InputError(!(request.fps >= 0.0 && request.fps < 1e6) ? "--fps: a frame rate is positive and finite"
                                                                 : "--fps and --timestamps: give one of them, not both");
  }
  if (folder && request.fps == 0.0 && request.timestamps.empty() &&
      !fs::exists(fs::path(request.input) / "timestamps.csv")) {
    throw InputError(request.input + ": a folder of images has no capture times: give --fps HZ or --timestamps CSV "
                     "(or put a timestamps.csv of file,t_s beside the images)");
  }
  report::check_new_or_empty(request.out_dir, "--out");
  const std::string intrinsics_path = session::resolve_config_file("cameras", request.intrinsics);
  const vision::CameraModel camera = vision::load_camera(intrinsics_path);
  const std::string bundle_path = session::resolve_config_file("bundles", request.bundle);
  const std::string tracker_path = session::resolve_config_file("vision", request.tracker);
  (void)vision::load_bundle(bundle_path);  // validated now: a replay would refuse it later
  (void)vision::load_detector_config(tracker_path);
  const std::vector<Stamp> stamps = request.timestamps.empty() ? std::vector<Stamp>{} : read_timestamps(request.timestamps);
  const bool indexed = folder && !stamps.empty() &&
                       std::all_of(stamps.begin(), stamps.end(), [](const Stamp& s) { return !s.file.empty(); });
  std::unique_ptr<vision::FrameSource> source =
      indexed ? std::make_unique<IndexedImages>(request.input, stamps, request.timestamps)
              : vision::open_frame_source(request.input, request.fps > 0.0 ? request.fps : camera.rate_hz);

  datasets::DatasetMeta meta;
  meta.exoservo_version = core::version();
  meta.created_utc = datasets::utc_now();
  meta.producer = "import";
  meta.files = {{"intrinsics", datasets::file_copy(intrinsics_path)},
                {"bundle", datasets::file_copy(bundle_path)},
                {"tracker", datasets::file_copy(tracker_path)}};
  datasets::WriterConfig config;
  config.images = true;
  config.loop = false;
  config.truth = false;
  config.wait_when_full = true;  // offline: wait for the PNG encoder, lose nothing
  CreatedDir created(request.out_dir);
  datasets::DatasetWriter writer(request.out_dir, std::move(meta), config);

  // A video's frame count is not known ahead: a count on a terminal, nothing in a log.
  const bool progress = request.show_progress && isatty(STDERR_FILENO) != 0;
  std::uint64_t frames = 0;
  std::int64_t origin_ns = 0;
  std::int64_t last_ns = -1;
  while (std::optional<vision::Frame> frame = source->next()) {
    const std::string which = fmt::format("{} frame {}", request.input, frames + 1);
    if (frame->image.width != camera.width || frame->image.height != camera.height) {
      throw InputError(fmt::format("{}: {}×{} px, but {} is for {}×{}", which, frame->image.width,
                                   frame->image.height, request.intrinsics, camera.width, camera.height));
    }
    std::int64_t t_ns = 0;
    if (!stamps.empty()) {
      if (frames >= stamps.size()) {
        throw InputError(fmt::format("{}: {} has only {} timestamps, and there are more frames", which,
                                     request.timestamps, stamps.size()));
      }
      t_ns = stamps[frames].t_ns;
    } else if (request.fps > 0.0) {
      t_ns = static_cast<std::int64_t>(std::llround(static_cast<double>(frames) * 1e9 / request.fps));
    } else {
      t_ns = datasets::to_ns(frame->t_capture);
    }
    if (frames == 0) {
      origin_ns = t_ns;  // the format's clock starts at zero with the first frame
    }
    t_ns -= origin_ns;
    if (t_ns <= last_ns) {
      throw InputError(fmt::format("{}: its capture time ({} ns) does not follow the last ({} ns); give --fps or "
                                   "--timestamps", which, t_ns, last_ns));
    }
    last_ns = t_ns;
    if (!writer.frame(t_ns, frames, frame->image)) {  // only when memory ran out (it waits for room)
      throw Error(which + ": could not be copied for writing (out of memory)");
    }
    ++frames;
    if (progress && frames % 100 == 0) {
      fmt::print(stderr, "\rimport: {} frames", frames);
    }
  }
  if (progress && frames >= 100) {
    fmt::print(stderr, "\n");
  }
  if (frames == 0) {
    throw InputError(request.input + ": no frames");
  }
  if (!stamps.empty() && stamps.size() != frames) {
    throw InputError(fmt::format("{}: {} timestamps for {} frames", request.timestamps, stamps.size(), frames));
  }
  writer.close();
  created.keep();
  const datasets::WriterStats stats = writer.stats();
  const double span = datasets::from_ns(last_ns);
  return fmt::format("imported {} frames of {} ({:.2f} s, {:.1f} Hz) → {} ({:.2f} MB)\n"
                     "  a camera-only dataset: `exoservo replay {} --out DIR` tracks its images\n",
                     frames, request.input, span, frames > 1 && span > 0 ? static_cast<double>(frames - 1) / span : 0.0,
                     request.out_dir, static_cast<double>(stats.bytes) / 1e6, request.out_dir);
}

}  // namespace exoservo::replay
