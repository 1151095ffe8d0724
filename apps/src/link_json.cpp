#include "link_json.hpp"

#include "exoservo/core/statistics.hpp"
#include "exoservo/report/metrics.hpp"

namespace exoservo::apps {

nlohmann::ordered_json link_json(const robotlink::RobotClient& client) {
  const robotlink::ClientCounters& c = client.counters();
  const std::vector<double>& rtt = client.round_trips();
  return {{"robot", "udp://" + client.robot().to_string()},
          {"protocol_version", robotlink::kProtocolVersion},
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
}

}  // namespace exoservo::apps
