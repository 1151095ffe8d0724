// A dataset's copies of the files its session read (meta.yaml `files`), written out for the
// loaders, which read files, and removed again when the replay ends; the calibration file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "exoservo/core/types.hpp"
#include "exoservo/datasets/meta.hpp"

namespace exoservo::apps {

class ExtractedFiles {
 public:
  ExtractedFiles(const std::string& dataset, const datasets::DatasetMeta& meta);
  ~ExtractedFiles();
  ExtractedFiles(const ExtractedFiles&) = delete;
  ExtractedFiles& operator=(const ExtractedFiles&) = delete;

  bool has(const std::string& role) const;
  /// The copy of `role`'s file; throws DatasetError naming the role when the dataset has none.
  std::string path(const std::string& role) const;
  /// The session copy with its camera's file names pointed at the copies (the loader would look
  /// the names up in this checkout otherwise).
  std::string self_contained_session() const;

 private:
  std::string dataset_;
  std::filesystem::path dir_;
  std::vector<std::string> roles_;
};

/// A calibration file, `T_base_cam: [16 numbers]` (row-major 4×4). Throws ConfigError naming the
/// field when it is not a rigid transform.
core::Isometry3 load_calibration(const std::string& path);

}  // namespace exoservo::apps
