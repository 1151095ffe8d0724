// A dataset's copies of the files its session read (meta.yaml `files`), written out for the
// loaders, which read files, and removed again when this goes: what a replay and a calibration
// from a recording load the session from.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "exoservo/datasets/meta.hpp"

namespace exoservo::datasets {

class ExtractedFiles {
 public:
  ExtractedFiles(const std::string& dataset, const DatasetMeta& meta);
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

}  // namespace exoservo::datasets
