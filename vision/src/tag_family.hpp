// The printed pattern of one AprilTag, from apriltag's family tables: what the simulated camera
// renders and the calibration target prints.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace exoservo::vision {

struct TagPattern {
  int total_width = 0;              ///< cells across, white ring included
  int width_at_border = 0;          ///< cells across the black border square (= the tag's size)
  std::vector<std::uint8_t> cells;  ///< total_width², row by row, 0 black, 255 white
};

/// Throws InputError when `id` is not in the family (the message gives its range).
TagPattern tag_pattern(const std::string& family, int id);
/// How many tags the family has (36h11: 587).
int family_codes(const std::string& family);

}  // namespace exoservo::vision
