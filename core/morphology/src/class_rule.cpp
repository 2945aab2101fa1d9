#include "meniscus/morphology/class_rule.hpp"

namespace meniscus::morphology {

namespace {

struct Definition {
  MorphologyClass morphology;
  std::string_view name;
  std::optional<ClassShape> shape;
};

constexpr std::array<Definition, kMorphologyClasses.size()> kDefinitions = {{
    {MorphologyClass::bridge, "bridge", ClassShape{2, 1}},
    {MorphologyClass::open_trimer, "open_trimer", ClassShape{3, 2}},
    {MorphologyClass::trimer, "trimer", ClassShape{3, 3}},
    {MorphologyClass::open_tetramer, "open_tetramer", ClassShape{4, 3}},
    {MorphologyClass::tetramer, "tetramer", ClassShape{4, 4}},
    {MorphologyClass::pentamer, "pentamer", ClassShape{4, 5}},
    {MorphologyClass::larger, "larger", std::nullopt},
    {MorphologyClass::irregular, "irregular", std::nullopt},
}};

const Definition& definition(MorphologyClass morphology) {
  return kDefinitions[static_cast<std::size_t>(morphology)];
}

}  // namespace

std::string_view name(MorphologyClass morphology) {
  return definition(morphology).name;
}

std::optional<ClassShape> shape_of(MorphologyClass morphology) {
  return definition(morphology).shape;
}

std::optional<MorphologyClass> classify(std::size_t grains, std::size_t bridges) {
  if (grains < 2 || bridges == 0) return std::nullopt;
  if (bridges + 1 < grains) return MorphologyClass::irregular;
  for (const Definition& d : kDefinitions) {
    if (d.shape && d.shape->grains == grains && d.shape->bridges == bridges) return d.morphology;
  }
  return MorphologyClass::larger;
}

}  // namespace meniscus::morphology
