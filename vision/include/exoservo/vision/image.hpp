// Images and frames as plain values, so no OpenCV type crosses a public header.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace exoservo::vision {

/// 8-bit image, row-major, `channels` interleaved (1 = gray, 3 = BGR as OpenCV stores it).
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> data;

  bool empty() const noexcept { return width <= 0 || height <= 0 || data.empty(); }
  std::uint8_t* row(int y) noexcept { return data.data() + static_cast<std::size_t>(y) * width * channels; }
  const std::uint8_t* row(int y) const noexcept { return data.data() + static_cast<std::size_t>(y) * width * channels; }
  /// "" when the buffer matches the declared size and the channel count is 1, 3 or 4; else why not.
  std::string problem() const;
};

/// Registered depth, mm, 0 where unknown (Kinect v1).
struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> data;
};

struct Frame {
  Image image;
  DepthImage depth;            ///< empty unless the source has depth
  double t_capture = 0.0;      ///< s on the source's clock
  std::uint64_t sequence = 0;  ///< 0, 1, 2, ... in the order produced
};

/// Reads an image file (anything OpenCV decodes). Throws InputError naming the file when it is
/// missing, unreadable, corrupt or empty.
Image load_image(const std::string& path);

/// Writes an image (format from the extension). Throws InputError on failure.
void save_image(const std::string& path, const Image& image);

/// The image as a JPEG file's bytes (quality 1–100), as a camera streaming MJPEG sends each frame.
/// Throws InputError on a malformed image or a quality outside 1–100.
std::vector<std::uint8_t> encode_jpeg(const Image& image, int quality = 90);

/// Gray copy of an image (1 channel as is; BGR and BGRA converted). Throws InputError on a
/// malformed image.
Image to_gray(const Image& image);

}  // namespace exoservo::vision
