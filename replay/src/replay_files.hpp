// What both replays (a session's, a camera-only dataset's) share: the tracker, the images' check,
// the report's head.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "exoservo/core/types.hpp"
#include "exoservo/datasets/extracted_files.hpp"
#include "exoservo/datasets/meta.hpp"

namespace exoservo::vision {
class TagTracker;
struct CameraModel;
}

namespace exoservo::replay {

struct ReplayRequest;

/// The tracker on `lens` (the session's: --intrinsics, a --calibration's, or the dataset's copy),
/// with --bundle and --tracker (a name or a file) or else the dataset's copies.
std::unique_ptr<vision::TagTracker> make_tracker(const ReplayRequest& request, const datasets::ExtractedFiles& files,
                                                 const vision::CameraModel& lens);

/// Every image cam0/data.csv names exists (decoding them is the replay's); their number. Throws
/// DatasetError naming the line of the first that is missing.
std::uint64_t check_images_present(const std::string& dataset);

/// report.html's head, title and a table of the replay section's figures.
std::string replay_html_head(const std::string& dataset, const std::string& what, const nlohmann::ordered_json& replay);


}  // namespace exoservo::replay
