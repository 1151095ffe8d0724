#include "exoservo/datasets/writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "csv.hpp"
#include "exoservo/core/error.hpp"

namespace exoservo::datasets {
namespace {

namespace fs = std::filesystem;
template <typename T>
using Ring = boost::lockfree::spsc_queue<T>;

// A tracker runs at 30 Hz and the loop drains these every tick: a few seconds of room is plenty,
// and a measurement row is 1.7 kB (its tag observations), so these rings are short.
constexpr std::size_t kMeasurementRing = 256;
constexpr std::size_t kEventRing = 256;
constexpr auto kIdle = std::chrono::milliseconds(2);
constexpr std::uint64_t kRowsPerWrite = 4096;

void make_empty_dir(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec) || !fs::is_empty(dir, ec)) {
      throw DatasetError(dir + ": exists and is not an empty folder (a recording never overwrites)");
    }
  } else if (!fs::create_directories(dir, ec)) {
    throw DatasetError(dir + ": cannot be created (" + ec.message() + ")");
  }
}

int open_stream(const std::string& dir, const char* stream, const std::string& header) {
  const std::string folder = dir + "/" + stream;
  std::error_code ec;
  fs::create_directories(folder, ec);
  const std::string path = folder + "/data.csv";
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw DatasetError(path + ": cannot be created (" + std::strerror(errno) + ")");
  }
  const std::string line = header + "\n";
  if (::write(fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
    ::close(fd);
    throw DatasetError(path + ": cannot be written");
  }
  return fd;
}

WriterConfig checked(const WriterConfig& c) {
  if (c.ring_rows == 0 || (c.images && c.image_slots == 0)) {
    throw DatasetError("dataset writer: the rings and the image slots must be positive");
  }
  return c;
}

}  // namespace

struct DatasetWriter::Impl {
  struct Slot {
    std::int64_t t_ns = 0;
    std::uint64_t sequence = 0;
    vision::Image image;
    bool valid = false;  // false: the copy failed, return the slot unwritten
  };

  std::string dir;
  DatasetMeta meta;
  WriterConfig config;
  Ring<JointRow> joints;
  Ring<MeasurementRow> measurements{kMeasurementRing};
  Ring<EventRow> events{kEventRing};
  Ring<TruthRow> truth;
  Ring<EstimateRow> estimates;
  std::vector<Slot> slots;
  Ring<std::size_t> free_slots;
  Ring<std::size_t> full_slots;
  int fd_joints = -1, fd_measurements = -1, fd_events = -1, fd_truth = -1, fd_estimates = -1, fd_camera = -1;
  struct Counters {
    std::atomic<std::uint64_t> written{0};
    std::atomic<std::uint64_t> dropped{0};
  } c_joints, c_measurements, c_events, c_truth, c_estimates, c_images;
  std::atomic<std::uint64_t> bytes{0};
  std::atomic<bool> stop{false};
  std::mutex failure_mutex;
  std::string failure;
  std::thread rows_thread;
  std::thread image_thread;
  bool closed = false;
  bool finished = false;

  Impl(std::string d, DatasetMeta m, WriterConfig cfg)
      : dir(std::move(d)),
        meta(std::move(m)),
        config(cfg),
        joints(cfg.ring_rows),
        truth(cfg.truth ? cfg.ring_rows : 1),
        estimates(cfg.ring_rows),
        slots(cfg.images ? cfg.image_slots : 0),
        free_slots(std::max<std::size_t>(cfg.image_slots, 1)),
        full_slots(std::max<std::size_t>(cfg.image_slots, 1)) {
    for (std::size_t i = 0; i < slots.size(); ++i) {
      free_slots.push(i);
    }
  }

  void fail(const std::string& what) {
    std::lock_guard<std::mutex> lock(failure_mutex);
    if (failure.empty()) {
      failure = what;
    }
  }

  void write_all(int fd, const std::string& text, const char* stream) {
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) {
        continue;
      }
      if (n <= 0) {
        fail(dir + "/" + stream + "/data.csv: write failed (" + std::strerror(errno) + ")");
        return;
      }
      done += static_cast<std::size_t>(n);
    }
    bytes.fetch_add(text.size(), std::memory_order_relaxed);
  }

  // Moves what a ring holds into its file, as whole lines; true if there was anything.
  template <typename Row>
  bool drain(Ring<Row>& ring, int fd, const char* stream, Counters& counters, std::string& buffer) {
    buffer.clear();
    std::uint64_t n = 0;
    Row row;
    while (n < kRowsPerWrite && ring.pop(row)) {  // bounded: the buffer never outgrows one batch
      csv::append(buffer, row);
      ++n;
    }
    if (n == 0) {
      return false;
    }
    write_all(fd, buffer, stream);
    counters.written.fetch_add(n, std::memory_order_relaxed);
    return true;
  }

  void rows_loop() {
    std::string buffer;
    buffer.reserve(std::size_t{1} << 20);
    for (;;) {
      const bool stopping = stop.load(std::memory_order_acquire);
      // Joints and estimates back to back: a kill between the two leaves the fewest joint rows
      // without their estimates (a replay stops at the last tick that has both).
      bool any = false;
      if (config.loop) {
        any = drain(joints, fd_joints, kJoints, c_joints, buffer);
        any = drain(estimates, fd_estimates, kEstimates, c_estimates, buffer) || any;
        any = drain(measurements, fd_measurements, kMeasurements, c_measurements, buffer) || any;
        any = drain(events, fd_events, kEvents, c_events, buffer) || any;
      }
      if (config.truth) {
        any = drain(truth, fd_truth, kTruth, c_truth, buffer) || any;
      }
      if (stopping && !any) {
        return;  // the producers had stopped before `stop`: the rings are empty for good
      }
      if (!any) {
        std::this_thread::sleep_for(kIdle);
      }
    }
  }

  void image_loop() {
    std::string line;
    for (;;) {
      const bool stopping = stop.load(std::memory_order_acquire);
      bool any = false;
      std::size_t i = 0;
      while (full_slots.pop(i)) {
        any = true;
        Slot& slot = slots[i];
        if (!slot.valid) {
          free_slots.push(i);
          continue;
        }
        const std::string name = std::to_string(slot.t_ns) + ".png";
        const std::string folder = dir + "/" + kCamera + "/data/";
        try {
          // Under a temporary name first: an image is either whole under its name or absent.
          vision::save_image(folder + std::to_string(slot.t_ns) + ".tmp.png", slot.image);
          fs::rename(folder + std::to_string(slot.t_ns) + ".tmp.png", folder + name);
          bytes.fetch_add(static_cast<std::uint64_t>(fs::file_size(folder + name)), std::memory_order_relaxed);
          line = std::to_string(slot.t_ns) + "," + name + "," + std::to_string(slot.sequence) + "\n";
          write_all(fd_camera, line, kCamera);
          c_images.written.fetch_add(1, std::memory_order_relaxed);
        } catch (const std::exception& e) {
          fail(e.what());
        }
        free_slots.push(i);
      }
      if (stopping && !any) {
        return;
      }
      if (!any) {
        std::this_thread::sleep_for(kIdle);
      }
    }
  }

  // Drains the rings, stops the threads, closes the files (once).
  void finish() noexcept {
    if (finished) {
      return;
    }
    finished = true;
    stop.store(true, std::memory_order_release);
    if (rows_thread.joinable()) {
      rows_thread.join();
    }
    if (image_thread.joinable()) {
      image_thread.join();
    }
    for (int fd : {fd_joints, fd_measurements, fd_events, fd_truth, fd_estimates, fd_camera}) {
      if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
      }
    }
  }

  WriterStats stats() const noexcept {
    WriterStats s;
    s.joints = c_joints.written;
    s.measurements = c_measurements.written;
    s.events = c_events.written;
    s.truth = c_truth.written;
    s.estimates = c_estimates.written;
    s.estimates_dropped = c_estimates.dropped;
    s.images = c_images.written;
    s.joints_dropped = c_joints.dropped;
    s.measurements_dropped = c_measurements.dropped;
    s.events_dropped = c_events.dropped;
    s.truth_dropped = c_truth.dropped;
    s.images_dropped = c_images.dropped;
    s.bytes = bytes;
    return s;
  }
};

DatasetWriter::DatasetWriter(const std::string& dir, DatasetMeta meta, WriterConfig config)
    : impl_(std::make_unique<Impl>(dir, std::move(meta), checked(config))) {
  Impl& d = *impl_;
  make_empty_dir(dir);
  d.meta.complete = false;
  write_meta(dir, d.meta);
  if (config.loop) {
    d.fd_joints = open_stream(dir, kJoints, joints_header());
    d.fd_measurements = open_stream(dir, kMeasurements, measurements_header());
    d.fd_events = open_stream(dir, kEvents, events_header());
    d.fd_estimates = open_stream(dir, kEstimates, estimates_header());
  }
  if (config.truth) {
    d.fd_truth = open_stream(dir, kTruth, truth_header());
  }
  if (config.images) {
    d.fd_camera = open_stream(dir, kCamera, camera_header());
    std::error_code ec;
    fs::create_directories(dir + "/" + kCamera + "/data", ec);
  }
  d.rows_thread = std::thread([&d] { d.rows_loop(); });
  if (config.images) {
    d.image_thread = std::thread([&d] { d.image_loop(); });
  }
}

DatasetWriter::~DatasetWriter() {
  // Not closed: the session did not end cleanly (an exception unwound it). Everything written
  // stays readable, and meta.yaml keeps saying complete: false.
  impl_->finish();
}

namespace {

// One push: at once, or (virtual time only) after the writer has made room; counted as dropped
// when the dataset has no such stream.
template <typename Ring, typename Row, typename Counters>
bool push(Ring& ring, const Row& row, Counters& counters, bool wait, bool stream = true) noexcept {
  if (!stream) {
    counters.dropped.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  while (!ring.push(row)) {
    if (!wait) {
      counters.dropped.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

}  // namespace

bool DatasetWriter::joints(const JointRow& row) noexcept {
  Impl& d = *impl_;
  return push(d.joints, row, d.c_joints, d.config.wait_when_full, d.config.loop);
}

bool DatasetWriter::measurement(const MeasurementRow& row) noexcept {
  return push(impl_->measurements, row, impl_->c_measurements, impl_->config.wait_when_full, impl_->config.loop);
}

bool DatasetWriter::event(const EventRow& row) noexcept {
  return push(impl_->events, row, impl_->c_events, impl_->config.wait_when_full, impl_->config.loop);
}

bool DatasetWriter::truth(const TruthRow& row) noexcept {
  return push(impl_->truth, row, impl_->c_truth, impl_->config.wait_when_full, impl_->config.truth);
}

bool DatasetWriter::estimate(const EstimateRow& row) noexcept {
  return push(impl_->estimates, row, impl_->c_estimates, impl_->config.wait_when_full, impl_->config.loop);
}

bool DatasetWriter::frame(std::int64_t t_capture_ns, std::uint64_t sequence, const vision::Image& image) noexcept {
  Impl& d = *impl_;
  std::size_t i = 0;
  while (!d.config.images || !d.free_slots.pop(i)) {
    if (!d.config.images || !d.config.wait_when_full) {
      d.c_images.dropped.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  Impl::Slot& slot = d.slots[i];
  slot.t_ns = t_capture_ns;
  slot.sequence = sequence;
  slot.image.width = image.width;
  slot.image.height = image.height;
  slot.image.channels = image.channels;
  bool copied = true;
  try {
    slot.image.data.assign(image.data.begin(), image.data.end());  // reuses the slot's buffer
  } catch (const std::bad_alloc&) {
    // Handed back through the image thread (the free list has one producer: that thread).
    copied = false;
    d.c_images.dropped.fetch_add(1, std::memory_order_relaxed);
  }
  slot.valid = copied;
  d.full_slots.push(i);
  return copied;
}

void DatasetWriter::close(std::optional<std::int64_t> robot_clock_offset_ns) {
  Impl& d = *impl_;
  if (d.closed) {
    return;
  }
  d.finish();
  d.closed = true;
  const WriterStats s = d.stats();
  d.meta.streams.clear();
  if (d.config.loop) {
    d.meta.streams = {{kJoints, s.joints, s.joints_dropped},
                      {kMeasurements, s.measurements, s.measurements_dropped},
                      {kEvents, s.events, s.events_dropped},
                      {kEstimates, s.estimates, s.estimates_dropped}};
  }
  if (d.config.truth) {
    d.meta.streams.push_back({kTruth, s.truth, s.truth_dropped});
  }
  if (d.config.images) {
    d.meta.streams.push_back({kCamera, s.images, s.images_dropped});
  }
  if (!d.failure.empty()) {
    throw DatasetError(d.failure);  // meta.yaml stays complete: false
  }
  d.meta.complete = true;
  d.meta.robot_clock_offset_ns = robot_clock_offset_ns;
  write_meta(d.dir, d.meta);
}

WriterStats DatasetWriter::stats() const noexcept { return impl_->stats(); }
const std::string& DatasetWriter::dir() const noexcept { return impl_->dir; }

}  // namespace exoservo::datasets
