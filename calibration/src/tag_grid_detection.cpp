#include "exoservo/calibration/intrinsics.hpp"
#include "exoservo/core/error.hpp"
#include "exoservo/vision/tag_tracker.hpp"

namespace exoservo::calibration {

ViewDetections detect_tag_grid(const vision::Image& image, const vision::TagGrid& grid, const std::string& name) {
  if (const std::string why = image.problem(); !why.empty()) {
    throw InputError(name + ": " + why);
  }
  // The tracker wants a camera: the corners it reports are the detector's, refined along the tag's
  // edges. The lens is what is being solved for: a pinhole guess without distortion (edges taken
  // as straight in the image; detecting again through the true lens changed no figure by more
  // than 0.4σ in the rendered tests).
  vision::CameraModel guess;
  guess.width = image.width;
  guess.height = image.height;
  guess.fx = guess.fy = image.width;
  guess.cx = 0.5 * (image.width - 1);
  guess.cy = 0.5 * (image.height - 1);
  const vision::TagBundle bundle = grid.bundle();
  vision::TagTracker tracker(guess, vision::single_tag_bundle(grid.first_id, grid.tag_size, grid.family));
  vision::Frame frame;
  frame.image = image;
  ViewDetections d;
  d.name = name;
  for (const core::TagObservation& tag : tracker.detect_all(frame, grid.tag_size)) {
    const int index = bundle.find(tag.id);
    if (index < 0) {
      continue;  // a tag of the family that is not on this grid
    }
    const vision::BundleTag& member = bundle.tags[static_cast<std::size_t>(index)];
    const auto corners = member.corners_tag();
    for (std::size_t k = 0; k < 4; ++k) {
      d.pixels.push_back(tag.corners[k]);
      d.points.push_back(member.T_ee_tag * corners[k]);
    }
  }
  return d;
}

}  // namespace exoservo::calibration
