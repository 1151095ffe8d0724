// Kinect v1 through libfreenect's synchronous API; a stub that says so when libfreenect is absent.
#pragma once

#include <memory>

#include "exoservo/vision/frame_source.hpp"

namespace exoservo::vision {

std::unique_ptr<FrameSource> open_kinect(int index);

}  // namespace exoservo::vision
