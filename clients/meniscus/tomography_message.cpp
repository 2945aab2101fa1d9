#include "tomography_message.hpp"

#include <filesystem>

#include "meniscus/morphology/class_rule.hpp"

namespace meniscus::cli {

v1::TomographyMorphology tomography_message(const morphology::TomographyMorphology& analysed,
                                            double voxel_size_m, const std::string& name,
                                            const std::string& material) {
  v1::TomographyMorphology m;
  m.set_file(analysed.source);
  m.set_name(name.empty() ? std::filesystem::path(analysed.source).stem().string() : name);
  m.set_material(material);
  if (analysed.metadata.liquid_content) m.set_liquid_content(*analysed.metadata.liquid_content);
  m.set_measured_liquid_content(analysed.liquid_content);
  if (analysed.metadata.strain) m.set_strain(*analysed.metadata.strain);
  m.set_beads(static_cast<std::uint32_t>(analysed.beads));
  m.set_voxel_size_m(voxel_size_m);
  for (const morphology::ClassRow& row : analysed.table.rows) {
    v1::MorphologyClass& c = *m.add_classes();
    c.set_name(std::string(morphology::name(row.morphology)));
    c.set_beads(row.beads);
    c.set_contacts(row.contacts);
    c.set_count(static_cast<double>(row.count));
    c.set_frequency(row.frequency);
    c.set_volume_m3(row.volume_m3);
  }
  for (const std::string& warning : analysed.warnings) m.add_warnings(warning);
  return m;
}

}  // namespace meniscus::cli
