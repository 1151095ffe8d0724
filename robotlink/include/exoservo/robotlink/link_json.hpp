// The driver link's counts as metrics.json's `link` section (docs/protocol.md): `run` and the
// fault matrix write the same keys.
#pragma once

#include <string>

#include "exoservo/robotlink/robot_client.hpp"

namespace exoservo::robotlink {

/// The client's counts and round-trip percentiles as a JSON object (text: no JSON type in this
/// header).
std::string link_json(const RobotClient& client);

}  // namespace exoservo::robotlink
