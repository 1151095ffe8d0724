#pragma once

namespace exoservo::core {

/// The project version, "MAJOR.MINOR.PATCH", from the top-level CMakeLists.txt.
const char* version() noexcept;

}  // namespace exoservo::core
