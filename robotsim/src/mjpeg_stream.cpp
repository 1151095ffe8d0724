#include "exoservo/robotsim/mjpeg_stream.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "exoservo/core/error.hpp"

namespace exoservo::robotsim {
namespace {
constexpr const char* kBoundary = "exoservoframe";
}

struct MjpegStream::Impl {
  httplib::Server server;
  std::thread thread;
  std::string url;
  std::mutex mutex;
  std::condition_variable changed;
  std::shared_ptr<const std::vector<std::uint8_t>> frame;  // the newest, shared with the senders
  std::uint64_t sequence = 0;                              // of `frame`; 0: none yet
  bool stopping = false;
  std::atomic<std::uint64_t> sent{0};
  std::atomic<bool> listening_done{false};

  // One client's stream: each call sends the newest frame it has not had, waiting for one up to
  // half a second (then returns to let the server check for its shutdown).
  bool send_next(std::uint64_t& last, httplib::DataSink& sink) {
    std::shared_ptr<const std::vector<std::uint8_t>> next;
    {
      std::unique_lock lock(mutex);
      changed.wait_for(lock, std::chrono::milliseconds(500), [&] { return stopping || sequence != last; });
      if (stopping) {
        return false;
      }
      if (sequence == last) {
        return true;
      }
      next = frame;
      last = sequence;
    }
    const std::string header = std::string("--") + kBoundary + "\r\nContent-Type: image/jpeg\r\nContent-Length: " +
                               std::to_string(next->size()) + "\r\n\r\n";
    if (!sink.write(header.data(), header.size()) ||
        !sink.write(reinterpret_cast<const char*>(next->data()), next->size()) || !sink.write("\r\n", 2)) {
      return false;  // the client has gone
    }
    sent.fetch_add(1, std::memory_order_relaxed);
    return true;
  }
};

MjpegStream::MjpegStream(const std::string& host, std::uint16_t port) : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  impl.server.Get(kPath, [&impl](const httplib::Request&, httplib::Response& response) {
    response.set_header("Cache-Control", "no-cache");
    auto last = std::make_shared<std::uint64_t>(0);
    response.set_chunked_content_provider(std::string("multipart/x-mixed-replace; boundary=") + kBoundary,
                                          [&impl, last](std::size_t, httplib::DataSink& sink) {
                                            return impl.send_next(*last, sink);
                                          });
  });
  impl.server.Get("/", [&impl](const httplib::Request&, httplib::Response& response) {
    response.set_content("exoservo robot-server camera: MJPEG at " + impl.url + "\n", "text/plain");
  });
  // Address reuse for a quick restart, but not port sharing (httplib's default adds SO_REUSEPORT,
  // which would let a second server take the same port silently).
  impl.server.set_socket_options([](socket_t sock) {
    const int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  const int bound = port == 0 ? impl.server.bind_to_any_port(host) : (impl.server.bind_to_port(host, port) ? port : -1);
  if (bound <= 0) {
    throw InputError("--camera-stream " + std::to_string(port) + ": cannot listen on " + host + ":" +
                     std::to_string(port) + " (in use, or not an address of this machine)");
  }
  impl.url = "http://" + host + ":" + std::to_string(bound) + kPath;
  impl.thread = std::thread([&impl] {
    impl.server.listen_after_bind();
    impl.listening_done.store(true);
  });
}

MjpegStream::~MjpegStream() {
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->changed.notify_all();
  // Server::stop() before the accept loop has started is lost (httplib): repeat it until the loop
  // has returned.
  while (!impl_->listening_done.load()) {
    impl_->server.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  impl_->thread.join();
}

void MjpegStream::publish(std::vector<std::uint8_t> jpeg) {
  auto frame = std::make_shared<const std::vector<std::uint8_t>>(std::move(jpeg));
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->frame = std::move(frame);
    ++impl_->sequence;
  }
  impl_->changed.notify_all();
}

std::string MjpegStream::url() const { return impl_->url; }

std::uint64_t MjpegStream::published() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->sequence;
}

std::uint64_t MjpegStream::sent() const noexcept { return impl_->sent.load(std::memory_order_relaxed); }

}  // namespace exoservo::robotsim
