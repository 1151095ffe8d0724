// What both replays (a session's, a camera-only dataset's) read and share: the dataset's copies of
// the files its session read (meta.yaml `files`), written out for the loaders, which read files,
// and removed again when the replay ends; the calibration file; the tracker; the images' check;
// the report's head.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "exoservo/core/types.hpp"
#include "exoservo/datasets/meta.hpp"

namespace exoservo::vision {
class TagTracker;
struct CameraModel;
}

namespace exoservo::apps {

struct ReplayRequest;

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

/// The tracker on `lens` (the session's: --intrinsics, a --calibration's, or the dataset's copy),
/// with --bundle and --tracker (a name or a file) or else the dataset's copies.
std::unique_ptr<vision::TagTracker> make_tracker(const ReplayRequest& request, const ExtractedFiles& files,
                                                 const vision::CameraModel& lens);

/// Every image cam0/data.csv names exists (decoding them is the replay's); their number. Throws
/// DatasetError naming the line of the first that is missing.
std::uint64_t check_images_present(const std::string& dataset);

/// report.html's head, title and a table of the replay section's figures.
std::string replay_html_head(const std::string& dataset, const std::string& what, const nlohmann::ordered_json& replay);


}  // namespace exoservo::apps
