#include "replay_files.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>

#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"

namespace exoservo::apps {

namespace fs = std::filesystem;

ExtractedFiles::ExtractedFiles(const std::string& dataset, const datasets::DatasetMeta& meta)
    : dataset_(dataset), dir_(fs::temp_directory_path() / ("exoservo-replay-" + std::to_string(getpid()))) {
  fs::remove_all(dir_);
  fs::create_directories(dir_);
  for (const auto& [role, text] : meta.files) {
    std::ofstream(dir_ / (role + ".yaml")) << text;
    roles_.push_back(role);
  }
}

ExtractedFiles::~ExtractedFiles() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

bool ExtractedFiles::has(const std::string& role) const {
  return std::find(roles_.begin(), roles_.end(), role) != roles_.end();
}

std::string ExtractedFiles::self_contained_session() const {
  YAML::Node session = YAML::LoadFile(path("session"));
  YAML::Node camera = session["camera"];
  if (camera && camera.IsMap()) {
    for (const auto& [key, role] : {std::pair<const char*, const char*>{"intrinsics", "intrinsics"},
                                    {"bundle", "bundle"},
                                    {"detector", "tracker"},
                                    {"simulated", "simulated_camera"}}) {
      if (has(role) && camera[key]) {
        camera[key] = path(role);
      }
    }
  }
  const std::string out = (dir_ / "session-self-contained.yaml").string();
  YAML::Emitter emitter;
  emitter << session;
  std::ofstream(out) << emitter.c_str() << "\n";
  return out;
}

std::string ExtractedFiles::path(const std::string& role) const {
  if (!has(role)) {
    const std::string option =
        role == "robot" || role == "session" || role == "exercise" ? "a dataset needs it" : "give one with --" + role;
    throw DatasetError(dataset_ + "/meta.yaml: no copy of the " + role + " file (" + option + ")");
  }
  return (dir_ / (role + ".yaml")).string();
}

core::Isometry3 load_calibration(const std::string& path) {
  const core::ConfigNode root = core::ConfigNode::load_file(path);
  root.allow_only({"T_base_cam"});
  const core::ConfigNode node = root.at("T_base_cam");
  const std::vector<double> v = node.as_doubles(16);
  Eigen::Matrix4d M;
  for (int i = 0; i < 16; ++i) {
    M(i / 4, i % 4) = v[static_cast<std::size_t>(i)];
  }
  const core::Matrix3 R = M.topLeftCorner<3, 3>();
  if ((R * R.transpose() - core::Matrix3::Identity()).norm() > 1e-6 || R.determinant() < 0.0 ||
      (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-12) {
    node.fail("not a rigid transform (an orthonormal rotation, last row 0 0 0 1)");
  }
  core::Isometry3 T = core::Isometry3::Identity();
  T.linear() = R;
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

}  // namespace exoservo::apps
