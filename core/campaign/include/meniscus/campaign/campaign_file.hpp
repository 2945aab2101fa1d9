#pragma once
// Reading a campaign file (meniscus.v1.Campaign as protobuf JSON, unknown fields refused by name)
// and the scene every cell of its grid starts from.
#include <string>
#include <string_view>

#include "meniscus/v1/campaign.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::campaign {

// Throw InputError naming `source` and the field.
v1::Campaign parse_campaign_json(std::string_view json, const std::string& source = "campaign");
v1::Campaign load_campaign_file(const std::string& path);

// The scene every cell starts from, named after the campaign:
// - `sample` (a path relative to `directory`, the campaign file's folder): the sample's grains,
//   material and liquid (core/twin's sample_scene) with the quick preset's knobs (400 grains,
//   strain 2.5, kappa 1e3, f 0.05); when the campaign is accuracy-targeted, without the four knobs
//   the target chooses (grains.count, run.strain, run.timestep_fraction,
//   material.stiffness_level);
// - then `base_scene`'s fields written over it (alone, it is the whole base);
// - the campaign's `accuracy` block, when given, replaces the base scene's.
// Throws InputError when the campaign has neither, or the sample file is not valid.
v1::Scene base_scene_of(const v1::Campaign& campaign, const std::string& directory);

struct LoadedCampaign {
  v1::Campaign campaign;
  v1::Scene base;  // base_scene_of(campaign, the file's folder)
};
LoadedCampaign load_campaign(const std::string& path);

}  // namespace meniscus::campaign
