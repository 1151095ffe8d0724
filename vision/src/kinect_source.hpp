// Kinect v1 through libfreenect's synchronous API. Built without libfreenect, open_kinect throws an
// InputError that says the build has no Kinect support (install-deps.sh installs it).
#pragma once

#include <memory>

#include "exoservo/vision/frame_source.hpp"

namespace exoservo::vision {

std::unique_ptr<FrameSource> open_kinect(int index);

}  // namespace exoservo::vision
