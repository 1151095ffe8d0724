#include "exoservo/vision/tag_bundle.hpp"

#include "exoservo/core/config_node.hpp"
#include "exoservo/core/error.hpp"

namespace exoservo::vision {

std::array<core::Vector3, 4> BundleTag::corners_tag() const {
  // apriltag's corner order: p[0] = (−1, +1) ... counter-clockwise in the image; y points down.
  const double h = size / 2.0;
  return {core::Vector3(-h, h, 0.0), core::Vector3(h, h, 0.0), core::Vector3(h, -h, 0.0), core::Vector3(-h, -h, 0.0)};
}

int TagBundle::find(int id) const noexcept {
  for (std::size_t i = 0; i < tags.size(); ++i) {
    if (tags[i].id == id) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool known_family(const std::string& family) noexcept {
  return family == "36h11" || family == "25h9" || family == "16h5" || family == "circle21h7";
}

TagBundle single_tag_bundle(int id, double size, const std::string& family) {
  if (!(size > 0.0) || size > 2.0) {
    throw InputError("tag size must be in (0, 2] m, got " + std::to_string(size));
  }
  if (!known_family(family)) {
    throw InputError("unknown tag family '" + family + "' (known: 36h11, 25h9, 16h5, circle21h7)");
  }
  TagBundle b;
  b.name = "tag " + std::to_string(id);
  b.family = family;
  BundleTag t;
  t.id = id;
  t.size = size;
  b.tags.push_back(t);
  return b;
}

TagBundle load_bundle(const std::string& path) {
  const core::ConfigNode root = core::ConfigNode::load_file(path);
  root.allow_only({"name", "description", "family", "tags"});
  TagBundle b;
  b.name = root.at("name").as_string();
  const core::ConfigNode family = root.at("family");
  b.family = family.as_string();
  if (!known_family(b.family)) {
    family.fail("unknown tag family (known: 36h11, 25h9, 16h5, circle21h7)");
  }
  const core::ConfigNode tags = root.at("tags");
  if (tags.size() == 0 || tags.size() > 8) {
    tags.fail("a bundle has 1 to 8 tags");
  }
  for (std::size_t i = 0; i < tags.size(); ++i) {
    const core::ConfigNode t = tags[i];
    t.allow_only({"id", "size_m", "T_ee_tag"});
    BundleTag tag;
    const core::ConfigNode id = t.at("id");
    tag.id = id.as_int_in(0, 586);
    if (b.find(tag.id) >= 0) {
      id.fail("duplicate tag id in the bundle");
    }
    tag.size = t.at("size_m").as_double_in(0.005, 2.0);
    const core::ConfigNode pose = t.at("T_ee_tag");
    pose.allow_only({"translation_m", "rpy_deg"});
    const core::Vector3 p = pose.at("translation_m").as_vector3();
    const core::Vector3 rpy = pose.at("rpy_deg").as_vector3() * (core::kPi / 180.0);
    tag.T_ee_tag.linear() =
        (Eigen::AngleAxisd(rpy[2], core::Vector3::UnitZ()) * Eigen::AngleAxisd(rpy[1], core::Vector3::UnitY()) *
         Eigen::AngleAxisd(rpy[0], core::Vector3::UnitX()))
            .toRotationMatrix();
    tag.T_ee_tag.translation() = p;
    b.tags.push_back(tag);
  }
  return b;
}

}  // namespace exoservo::vision
