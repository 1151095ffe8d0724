#include "exoservo/vision/camera_file.hpp"

#include <fstream>
#include <initializer_list>
#include <opencv2/core.hpp>
#include <sstream>

#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/core/number_text.hpp"

namespace exoservo::vision {
namespace {

[[noreturn]] void field_error(const std::string& path, const std::string& field, const std::string& problem) {
  throw ConfigError(path, 0, field, "", problem);
}

std::string head_of(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw ConfigError(path, 0, "", "", "cannot open the file for reading");
  }
  std::string head(64, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

// OpenCV FileStorage (YAML with %YAML:1.0 and !!opencv-matrix, or XML): cv::FileStorage reads it.
CameraModel load_opencv(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) {
      throw ConfigError(path, 0, "", "", "OpenCV cannot parse the file");
    }
  } catch (const cv::Exception& e) {
    throw ConfigError(path, 0, "", "", std::string("OpenCV cannot parse the file: ") + e.err);
  }
  CameraModel c;
  const auto read_matrix = [&](const char* name, int min_elements, int max_elements) {
    const cv::FileNode node = fs[name];
    if (node.empty()) {
      field_error(path, name, "missing field");
    }
    cv::Mat m;
    try {
      node >> m;
    } catch (const cv::Exception&) {
      field_error(path, name, "is not a matrix");
    }
    if (m.empty() || static_cast<int>(m.total()) < min_elements || static_cast<int>(m.total()) > max_elements) {
      field_error(path, name,
                  "has " + std::to_string(m.total()) + " elements, expected " + std::to_string(min_elements) +
                      (max_elements != min_elements ? " to " + std::to_string(max_elements) : ""));
    }
    m.convertTo(m, CV_64F);
    return m.reshape(1, 1);
  };
  const auto read_int = [&](const char* name) {
    const cv::FileNode node = fs[name];
    if (node.empty() || !node.isInt()) {
      field_error(path, name, node.empty() ? "missing field" : "expected an integer");
    }
    return static_cast<int>(node);
  };
  const cv::Mat K = read_matrix("camera_matrix", 9, 9);
  const cv::Mat D = read_matrix("distortion_coefficients", 4, 14);
  c.width = read_int("image_width");
  c.height = read_int("image_height");
  c.fx = K.at<double>(0);
  c.cx = K.at<double>(2);
  c.fy = K.at<double>(4);
  c.cy = K.at<double>(5);
  // exoservo's key for the lens (OpenCV's FileStorage has none): a fisheye file says so.
  const cv::FileNode model = fs["distortion_model"];
  if (!model.empty() && (!model.isString() || (static_cast<std::string>(model) != "fisheye" &&
                                               static_cast<std::string>(model) != "radial-tangential"))) {
    field_error(path, "distortion_model", "expected fisheye or radial-tangential");
  }
  if (!model.empty() && static_cast<std::string>(model) == "fisheye") {
    if (D.total() != 4) {
      field_error(path, "distortion_coefficients", "a fisheye lens has 4 coefficients (k1 k2 k3 k4)");
    }
    c.lens = Lens::kFisheye;
    c.k1 = D.at<double>(0);
    c.k2 = D.at<double>(1);
    c.k3 = D.at<double>(2);
    c.k4 = D.at<double>(3);
  } else {
    c.k1 = D.at<double>(0);
    c.k2 = D.at<double>(1);
    c.p1 = D.at<double>(2);
    c.p2 = D.at<double>(3);
    c.k3 = D.total() > 4 ? D.at<double>(4) : 0.0;
    for (std::size_t i = 5; i < D.total(); ++i) {
      if (D.at<double>(static_cast<int>(i)) != 0.0) {
        field_error(path, "distortion_coefficients",
                    "only the five-coefficient radial–tangential model and the fisheye model are supported");
      }
    }
  }
  if (!fs["frame_rate_hz"].empty()) {
    c.rate_hz = static_cast<double>(fs["frame_rate_hz"]);
  }
  return c;
}

// ROS camera_info YAML.
CameraModel load_ros(const std::string& path) {
  const core::ConfigNode root = core::ConfigNode::load_file(path);
  root.allow_only({"image_width", "image_height", "camera_name", "camera_matrix", "distortion_model",
                   "distortion_coefficients", "rectification_matrix", "projection_matrix", "frame_rate_hz"});
  CameraModel c;
  c.width = root.at("image_width").as_int_in(1, 20000);
  c.height = root.at("image_height").as_int_in(1, 20000);
  if (const auto name = root.find("camera_name")) {
    c.name = name->as_string();
  }
  const core::ConfigNode K = root.at("camera_matrix").at("data");
  const std::vector<double> k = K.as_doubles(9);
  c.fx = k[0];
  c.cx = k[2];
  c.fy = k[4];
  c.cy = k[5];
  bool fisheye = false;
  if (const auto model = root.find("distortion_model")) {
    const std::string m = model->as_string();
    if (m != "plumb_bob" && m != "rational_polynomial" && m != "equidistant") {
      model->fail("only plumb_bob (radial–tangential) and equidistant (fisheye) distortion are supported");
    }
    fisheye = m == "equidistant";
  }
  const core::ConfigNode Dnode = root.at("distortion_coefficients").at("data");
  const std::size_t n = Dnode.size();
  if (fisheye) {
    if (n != 4) {
      Dnode.fail("expected 4 equidistant coefficients (k1, k2, k3, k4)");
    }
    const std::vector<double> d = Dnode.as_doubles(4);
    c.lens = Lens::kFisheye;
    c.k1 = d[0];
    c.k2 = d[1];
    c.k3 = d[2];
    c.k4 = d[3];
    if (const auto rate = root.find("frame_rate_hz")) {
      c.rate_hz = rate->as_double_in(0.1, 1000.0);
    }
    return c;
  }
  if (n != 4 && n != 5) {
    Dnode.fail("expected 4 or 5 distortion coefficients (k1, k2, p1, p2[, k3])");
  }
  const std::vector<double> d = Dnode.as_doubles(n);
  c.k1 = d[0];
  c.k2 = d[1];
  c.p1 = d[2];
  c.p2 = d[3];
  c.k3 = n == 5 ? d[4] : 0.0;
  if (const auto rate = root.find("frame_rate_hz")) {
    c.rate_hz = rate->as_double_in(0.1, 1000.0);
  }
  return c;
}

}  // namespace

CameraModel load_camera(const std::string& path) {
  const std::string head = head_of(path);
  const bool opencv = head.rfind("%YAML:1.0", 0) == 0 || head.rfind("<?xml", 0) == 0 ||
                      head.find("opencv_storage") != std::string::npos;
  CameraModel c = opencv ? load_opencv(path) : load_ros(path);
  const CameraModel::Problem problem = c.problem();
  if (!problem.message.empty()) {
    throw ConfigError(path, 0, problem.field, "", problem.message);
  }
  if (c.name.empty()) {
    c.name = path;
  }
  return c;
}

namespace {

std::string opencv_text(const CameraModel& c) {
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "image_width" << c.width << "image_height" << c.height;
  const cv::Mat K = (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
  if (c.lens == Lens::kFisheye) {
    const cv::Mat D = (cv::Mat_<double>(1, 4) << c.k1, c.k2, c.k3, c.k4);
    fs << "distortion_model" << "fisheye";
    fs << "camera_matrix" << K << "distortion_coefficients" << D << "frame_rate_hz" << c.rate_hz;
  } else {
    const cv::Mat D = (cv::Mat_<double>(1, 5) << c.k1, c.k2, c.p1, c.p2, c.k3);
    fs << "camera_matrix" << K << "distortion_coefficients" << D << "frame_rate_hz" << c.rate_hz;
  }
  return fs.releaseAndGetString();
}

std::string ros_text(const CameraModel& c) {
  const auto list = [](std::initializer_list<double> values) {
    std::string s = "[";
    for (const double v : values) {
      if (s.size() > 1) {
        s += ", ";
      }
      core::append_number(s, v);
    }
    return s + "]";
  };
  std::string name = c.name.empty() ? "camera" : c.name;
  for (char& ch : name) {
    if (ch == '"' || ch == '\\' || ch == '\n') {
      ch = '_';  // kept out of the quoted YAML string
    }
  }
  std::string s = "image_width: " + std::to_string(c.width) + "\nimage_height: " + std::to_string(c.height) + "\n";
  s += "camera_name: \"" + name + "\"\n";
  s += "camera_matrix:\n  rows: 3\n  cols: 3\n  data: " + list({c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1}) + "\n";
  if (c.lens == Lens::kFisheye) {
    s += "distortion_model: equidistant\n";
    s += "distortion_coefficients:\n  rows: 1\n  cols: 4\n  data: " + list({c.k1, c.k2, c.k3, c.k4}) + "\n";
  } else {
    s += "distortion_model: plumb_bob\n";
    s += "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: " + list({c.k1, c.k2, c.p1, c.p2, c.k3}) + "\n";
  }
  s += "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: " + list({1, 0, 0, 0, 1, 0, 0, 0, 1}) + "\n";
  s += "projection_matrix:\n  rows: 3\n  cols: 4\n  data: " + list({c.fx, 0, c.cx, 0, 0, c.fy, c.cy, 0, 0, 0, 1, 0}) + "\n";
  std::string rate;
  core::append_number(rate, c.rate_hz);
  return s + "frame_rate_hz: " + rate + "\n";
}

}  // namespace

std::string camera_file_text(const CameraModel& camera, CameraFileFormat format) {
  camera.validate("camera file");
  return format == CameraFileFormat::kOpenCv ? opencv_text(camera) : ros_text(camera);
}

void save_camera(const std::string& path, const CameraModel& camera, CameraFileFormat format) {
  const std::string text = camera_file_text(camera, format);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) {
    throw InputError(path + ": cannot write the file");
  }
}

}  // namespace exoservo::vision
