#include "exoservo/datasets/extracted_files.hpp"

#include <stdlib.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>

#include "exoservo/core/error.hpp"

namespace exoservo::datasets {

namespace fs = std::filesystem;

namespace {

// A new private folder under the temporary directory (mkdtemp: a name nobody else holds).
fs::path make_temp_dir() {
  std::string pattern = (fs::temp_directory_path() / "exoservo-replay-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw Error("cannot create a temporary folder under " + fs::temp_directory_path().string() + " for the replay");
  }
  return pattern;
}

}  // namespace

ExtractedFiles::ExtractedFiles(const std::string& dataset, const datasets::DatasetMeta& meta)
    : dataset_(dataset), dir_(make_temp_dir()) {
  for (const auto& [role, text] : meta.files) {
    std::ofstream out(dir_ / (role + ".yaml"));
    out << text;
    if (!out.flush()) {
      fs::remove_all(dir_);
      throw Error((dir_ / (role + ".yaml")).string() + ": cannot be written (the temporary folder is full?)");
    }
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

}  // namespace exoservo::datasets
