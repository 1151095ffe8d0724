// A bundle of AprilTags on the hand cuff: their ids, sizes and poses in the end-effector frame.
// The bundle frame is the end effector's, so a bundle pose is T_cam_ee. A single tag is a bundle
// of one. YAML layout in config/bundles/ (the files document it).
//
// Tag frame (apriltag's convention): origin at the tag's centre, x to the right and y down as the
// tag is printed, z into the tag (away from a camera that faces it). The size is the side of the
// black border's outer square.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "exoservo/core/types.hpp"

namespace exoservo::vision {

struct BundleTag {
  int id = 0;
  double size = 0.0;  ///< m
  core::Isometry3 T_ee_tag = core::Isometry3::Identity();
  /// The four corners in the tag frame, in the order the detector reports them.
  std::array<core::Vector3, 4> corners_tag() const;
};

struct TagBundle {
  std::string name;
  std::string family = "36h11";
  std::vector<BundleTag> tags;
  /// Index into tags, or −1.
  int find(int id) const noexcept;
};

/// A bundle of one tag of `size` at the end-effector origin.
TagBundle single_tag_bundle(int id, double size, const std::string& family = "36h11");

/// Reads a bundle file. Duplicate ids, a non-positive size, an unknown family, a missing field are
/// ConfigErrors naming the file, key and value.
TagBundle load_bundle(const std::string& path);

/// Families the detector knows: 36h11, 25h9, 16h5, circle21h7, circle49h12, custom48h12,
/// standard41h12, standard52h13.
bool known_family(const std::string& family) noexcept;

}  // namespace exoservo::vision
