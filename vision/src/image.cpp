#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "exoservo/core/error.hpp"
#include "opencv_conversions.hpp"

namespace exoservo::vision {

std::string Image::problem() const {
  if (width <= 0 || height <= 0) {
    return "zero-size image (" + std::to_string(width) + "×" + std::to_string(height) + ")";
  }
  if (channels != 1 && channels != 3 && channels != 4) {
    return "unsupported channel count " + std::to_string(channels) + " (expected 1, 3 or 4)";
  }
  if (data.size() != static_cast<std::size_t>(width) * height * channels) {
    return "buffer holds " + std::to_string(data.size()) + " bytes, the size says " +
           std::to_string(static_cast<std::size_t>(width) * height * channels);
  }
  return "";
}

cv::Mat as_mat(const Image& image) {
  return cv::Mat(image.height, image.width, CV_8UC(image.channels), const_cast<std::uint8_t*>(image.data.data()));
}

Image from_mat(const cv::Mat& mat) {
  if (mat.depth() != CV_8U) {
    throw InputError("image is not 8-bit (OpenCV depth " + std::to_string(mat.depth()) + ")");
  }
  Image out;
  out.width = mat.cols;
  out.height = mat.rows;
  out.channels = mat.channels();
  out.data.resize(static_cast<std::size_t>(out.width) * out.height * out.channels);
  const cv::Mat target(mat.rows, mat.cols, mat.type(), out.data.data());
  mat.copyTo(target);
  return out;
}

Image load_image(const std::string& path) {
  cv::Mat mat;
  try {
    mat = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot decode the image: " + e.err);
  }
  if (mat.empty()) {
    throw InputError(path + ": cannot read an image from it (missing, unreadable, corrupt or not an image)");
  }
  if (mat.depth() != CV_8U) {
    mat.convertTo(mat, CV_8U, mat.depth() == CV_16U ? 1.0 / 256.0 : 1.0);
  }
  return from_mat(mat);
}

std::vector<std::uint8_t> encode_jpeg(const Image& image, int quality) {
  const std::string problem = image.problem();
  if (!problem.empty()) {
    throw InputError("JPEG encoding: " + problem);
  }
  if (quality < 1 || quality > 100) {
    throw InputError("JPEG encoding: quality " + std::to_string(quality) + " is outside 1–100");
  }
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".jpg", as_mat(image), bytes, {cv::IMWRITE_JPEG_QUALITY, quality})) {
    throw InputError("JPEG encoding failed");
  }
  return bytes;
}

void save_image(const std::string& path, const Image& image) {
  const std::string problem = image.problem();
  if (!problem.empty()) {
    throw InputError(path + ": " + problem);
  }
  bool ok = false;
  try {
    ok = cv::imwrite(path, as_mat(image));
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot write the image: " + e.err);
  }
  if (!ok) {
    throw InputError(path + ": cannot write the image");
  }
}

Image to_gray(const Image& image) {
  const std::string problem = image.problem();
  if (!problem.empty()) {
    throw InputError("image: " + problem);
  }
  if (image.channels == 1) {
    return image;
  }
  cv::Mat gray;
  cv::cvtColor(as_mat(image), gray, image.channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  return from_mat(gray);
}

}  // namespace exoservo::vision
