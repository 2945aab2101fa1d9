// The morphology of tomography volumes: stored with its sample, listed newest first, filtered by
// liquid content and material, read back field for field.
#include <gtest/gtest.h>

#include "meniscus/storage/schema.hpp"
#include "meniscus/storage/tomography_store.hpp"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

v1::TomographyMorphology volume(const std::string& file, double liquid_content, double strain) {
  v1::TomographyMorphology m;
  m.set_file(file);
  m.set_name("PS 500 um");
  m.set_material("PS");
  m.set_liquid_content(liquid_content);
  m.set_measured_liquid_content(liquid_content * 0.97);
  m.set_strain(strain);
  m.set_beads(812);
  m.set_voxel_size_m(12e-6);
  v1::MorphologyClass& bridge = *m.add_classes();
  bridge.set_name("bridge");
  bridge.set_beads(2);
  bridge.set_contacts(1);
  bridge.set_count(1500);
  bridge.set_frequency(0.9);
  bridge.set_volume_m3(3e-12);
  m.add_warnings("5 beads cut by the region of interest");
  return m;
}

TEST(TomographyStore, StoredVolumesListNewestFirstWithTheirClasses) {
  testing::TempDatabase file;
  Database db = open_and_migrate(file.path());
  TomographyStore store(db);
  const v1::StoredTomography first = store.put(volume("a.json", 0.03, 0), "rheometer");
  const v1::StoredTomography second = store.put(volume("b.json", 0.03, 12), "rheometer");
  EXPECT_LT(first.id(), second.id());
  EXPECT_EQ(first.client(), "rheometer");
  EXPECT_GT(first.stored_unix_ms(), 0);

  const auto listed = store.list({});
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[0].id(), second.id());
  EXPECT_EQ(listed[0].morphology().SerializeAsString(),
            volume("b.json", 0.03, 12).SerializeAsString());
  EXPECT_EQ(listed[1].morphology().classes(0).name(), "bridge");
}

TEST(TomographyStore, FiltersByLiquidContentAndMaterialAndLimits) {
  testing::TempDatabase file;
  Database db = open_and_migrate(file.path());
  TomographyStore store(db);
  store.put(volume("a", 0.015, 0), "lab");
  store.put(volume("b", 0.03, 0), "lab");
  store.put(volume("c", 0.03, 35), "lab");
  v1::TomographyMorphology unknown = volume("d", 0, 0);
  unknown.clear_liquid_content();
  unknown.clear_strain();
  store.put(unknown, "lab");

  TomographyFilter wet;
  wet.liquid_content = 0.03;
  EXPECT_EQ(store.list(wet).size(), 2u);
  wet.limit = 1;
  ASSERT_EQ(store.list(wet).size(), 1u);
  EXPECT_EQ(store.list(wet)[0].morphology().file(), "c");

  TomographyFilter glass;
  glass.material = "glass";
  EXPECT_TRUE(store.list(glass).empty());

  const auto all = store.list({});
  ASSERT_EQ(all.size(), 4u);
  EXPECT_FALSE(all[0].morphology().has_liquid_content());  // NULL stays unset
  EXPECT_FALSE(all[0].morphology().has_strain());
}

}  // namespace
}  // namespace meniscus::storage
