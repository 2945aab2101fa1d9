#include "meniscus/storage/tomography_store.hpp"

#include "meniscus/proto/json.hpp"
#include "meniscus/storage/job_store.hpp"
#include "stored_json.hpp"

namespace meniscus::storage {
namespace {

constexpr double kLiquidContentTolerance = 1e-9;

template <class T>
std::optional<T> optional_of(bool has, T value) {
  return has ? std::optional<T>(value) : std::nullopt;
}

}  // namespace

v1::StoredTomography TomographyStore::put(const v1::TomographyMorphology& morphology,
                                          const std::string& client) {
  const std::int64_t now = now_unix_ms();
  db_.prepare(
         "INSERT INTO tomographies (file, name, material, liquid_content, measured_liquid_content, "
         "strain, beads, voxel_size_m, morphology_json, client, stored_unix_ms) "
         "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind_all(morphology.file(), morphology.name(), morphology.material(),
                optional_of(morphology.has_liquid_content(), morphology.liquid_content()),
                morphology.measured_liquid_content(),
                optional_of(morphology.has_strain(), morphology.strain()), morphology.beads(),
                morphology.voxel_size_m(), proto::to_json(morphology), client, now)
      .run();
  v1::StoredTomography stored;
  stored.set_id(static_cast<std::uint64_t>(db_.last_insert_rowid()));
  *stored.mutable_morphology() = morphology;
  stored.set_client(client);
  stored.set_stored_unix_ms(now);
  return stored;
}

std::vector<v1::StoredTomography> TomographyStore::list(const TomographyFilter& filter) {
  Statement rows = db_.prepare(
      "SELECT tomography_id, morphology_json, client, stored_unix_ms FROM tomographies "
      "WHERE (?1 IS NULL OR abs(liquid_content - ?1) <= ?2) AND (?3 = '' OR material = ?3) "
      "ORDER BY tomography_id DESC LIMIT ?4");
  rows.bind_all(filter.liquid_content, kLiquidContentTolerance, filter.material,
                filter.limit == 0 ? std::int64_t{-1} : std::int64_t{filter.limit});
  std::vector<v1::StoredTomography> listed;
  while (rows.step()) {
    v1::StoredTomography& stored = listed.emplace_back();
    stored.set_id(static_cast<std::uint64_t>(rows.column_int(0)));
    *stored.mutable_morphology() = stored_message<v1::TomographyMorphology>(
        rows.column_text(1), "tomographies.morphology_json");
    stored.set_client(rows.column_text(2));
    stored.set_stored_unix_ms(rows.column_int(3));
  }
  return listed;
}

}  // namespace meniscus::storage
