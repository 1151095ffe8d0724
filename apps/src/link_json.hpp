// The driver link's counts as metrics.json's `link` section (docs/protocol.md): `run` and the
// fault matrix write the same keys.
#pragma once

#include <nlohmann/json.hpp>

#include "exoservo/robotlink/robot_client.hpp"

namespace exoservo::apps {

nlohmann::ordered_json link_json(const robotlink::RobotClient& client);

}  // namespace exoservo::apps
