#include "tag_family.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCircle21h7.h>

#include <cstdlib>
#include <memory>

#include "exoservo/core/error.hpp"

namespace exoservo::vision {
namespace {

// One family's tables, destroyed with the family's own function.
struct Family {
  explicit Family(const std::string& name)
      : name_(name),
        fam_(name == "25h9"         ? tag25h9_create()
             : name == "16h5"       ? tag16h5_create()
             : name == "circle21h7" ? tagCircle21h7_create()
                                    : tag36h11_create()) {}
  ~Family() {
    name_ == "25h9"         ? tag25h9_destroy(fam_)
    : name_ == "16h5"       ? tag16h5_destroy(fam_)
    : name_ == "circle21h7" ? tagCircle21h7_destroy(fam_)
                            : tag36h11_destroy(fam_);
  }
  Family(const Family&) = delete;
  Family& operator=(const Family&) = delete;
  apriltag_family_t* get() const noexcept { return fam_; }

 private:
  std::string name_;
  apriltag_family_t* fam_;
};

}  // namespace

int family_codes(const std::string& family) {
  const Family fam(family);
  return static_cast<int>(fam.get()->ncodes);
}

TagPattern tag_pattern(const std::string& family, int id) {
  const Family fam(family);
  if (id < 0 || static_cast<std::uint32_t>(id) >= fam.get()->ncodes) {
    throw InputError("tag id " + std::to_string(id) + " is not in family " + family + " (0.." +
                     std::to_string(fam.get()->ncodes - 1) + ")");
  }
  image_u8_t* im = apriltag_to_image(fam.get(), static_cast<std::uint32_t>(id));
  TagPattern t;
  t.total_width = fam.get()->total_width;
  t.width_at_border = fam.get()->width_at_border;
  t.cells.resize(static_cast<std::size_t>(im->width * im->height));
  for (int y = 0; y < im->height; ++y) {
    for (int x = 0; x < im->width; ++x) {
      t.cells[static_cast<std::size_t>(y * im->width + x)] = im->buf[y * im->stride + x] > 127 ? 255 : 0;
    }
  }
  // image_u8_destroy is not exported by Debian's libapriltag 3.3; it frees exactly these two
  // calloc'd blocks (apriltag common/image_u8.c).
  std::free(im->buf);
  std::free(im);
  return t;
}

}  // namespace exoservo::vision
