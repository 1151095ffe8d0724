#include "exoservo/robotlink/link_json.hpp"

#include <nlohmann/json.hpp>

#include "exoservo/core/statistics.hpp"

namespace exoservo::robotlink {

std::string link_json(const RobotClient& client) {
  const ClientCounters& c = client.counters();
  const std::vector<double>& rtt = client.round_trips();
  const nlohmann::ordered_json j = {{"robot", "udp://" + client.robot().to_string()},
          {"protocol_version", kProtocolVersion},
          {"states", c.states},
          {"lost", c.lost},
          {"duplicates", c.duplicates},
          {"reordered", c.reordered},
          {"late", c.late},
          {"corrupt", c.corrupt},
          {"wrong_version", c.wrong_version},
          {"foreign", c.foreign},
          {"stale_ticks", c.stale_ticks},
          {"commands_sent", c.commands_sent},
          {"send_failures", c.send_failures},
          {"round_trip_ms_p50", 1000.0 * core::percentile(rtt, 50)},
          {"round_trip_ms_p99", 1000.0 * core::percentile(rtt, 99)},
          {"round_trip_ms_max", 1000.0 * core::percentile(rtt, 100)}};
  return j.dump();
}

}  // namespace exoservo::robotlink
