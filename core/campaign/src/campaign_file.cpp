#include "meniscus/campaign/campaign_file.hpp"

#include <filesystem>

#include "json_message.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/twin/auto_scene.hpp"

namespace meniscus::campaign {
namespace {

// The four knobs an accuracy target chooses (core/accuracy/choose.hpp): a preset must not fix them.
void clear_accuracy_knobs(v1::Scene& scene) {
  scene.mutable_grains()->clear_count();
  scene.mutable_run()->clear_strain();
  scene.mutable_run()->clear_timestep_fraction();
  scene.mutable_material()->clear_stiffness_level();
}

v1::Scene scene_of_sample(const std::string& path, bool accuracy_targeted) {
  const v1::Sample sample = experiment::load_sample_file(path);
  v1::Scene scene = twin::sample_scene(twin::sample_description(sample));
  twin::apply_preset_knobs(scene, twin::AccuracyPreset::kQuick);
  if (accuracy_targeted) clear_accuracy_knobs(scene);
  return scene;
}

}  // namespace

v1::Campaign parse_campaign_json(std::string_view json, const std::string& source) {
  v1::Campaign campaign;
  detail::parse_json_message(json, campaign, source, "campaign");
  return campaign;
}

v1::Campaign load_campaign_file(const std::string& path) {
  return parse_campaign_json(experiment::read_file_bytes(path), path);
}

v1::Scene base_scene_of(const v1::Campaign& campaign, const std::string& directory) {
  if (campaign.sample().empty() && !campaign.has_base_scene())
    throw InputError("base_scene", "give base_scene (a scene) or sample (a sample file)");
  v1::Scene scene;
  if (!campaign.sample().empty()) {
    const std::filesystem::path sample = campaign.sample();
    const bool targeted = campaign.has_accuracy() || campaign.base_scene().has_accuracy();
    scene =
        scene_of_sample(sample.is_absolute() ? sample.string()
                                             : (std::filesystem::path(directory) / sample).string(),
                        targeted);
  }
  scene.MergeFrom(campaign.base_scene());
  if (campaign.has_accuracy()) *scene.mutable_accuracy() = campaign.accuracy();
  if (!campaign.name().empty()) scene.set_name(campaign.name());
  return scene;
}

LoadedCampaign load_campaign(const std::string& path) {
  LoadedCampaign loaded;
  loaded.campaign = load_campaign_file(path);
  loaded.base = base_scene_of(loaded.campaign, std::filesystem::path(path).parent_path().string());
  return loaded;
}

}  // namespace meniscus::campaign
