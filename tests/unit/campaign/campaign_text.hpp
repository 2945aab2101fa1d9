#pragma once
// Campaigns written inline for the tests: the lab's beads and oil (as examples/samples/), the
// examples folder as the campaign file's folder.
#include <string>

#include "meniscus/campaign/campaign_file.hpp"

namespace meniscus::campaign::testing {

inline const std::string kCampaignsDir = std::string(MENISCUS_EXAMPLES_DIR) + "/campaigns";

// {"name": "t", "sample": "../samples/ps500-silicone-eps0.03.json", <rest>}
inline std::string sample_campaign(const std::string& rest) {
  return R"({"name": "t", "sample": "../samples/ps500-silicone-eps0.03.json", )" + rest + "}";
}

inline LoadedCampaign parse(const std::string& json) {
  LoadedCampaign loaded;
  loaded.campaign = parse_campaign_json(json, "test.json");
  loaded.base = base_scene_of(loaded.campaign, kCampaignsDir);
  return loaded;
}

}  // namespace meniscus::campaign::testing
