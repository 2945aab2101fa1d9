#pragma once
// Typed access to the morphology of tomography volumes (table tomographies). Same conventions
// as JobStore: writes on the writer thread (or a CLI's own connection with --db), reads on a
// connection of their own.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/storage/database.hpp"
#include "meniscus/v1/morphology.pb.h"

namespace meniscus::storage {

struct TomographyFilter {
  std::optional<double> liquid_content;  // matched within 1e-9
  std::string material;                  // empty: any
  std::uint32_t limit = 0;               // 0: all
};

class TomographyStore {
 public:
  explicit TomographyStore(Database& db) : db_(db) {}

  v1::StoredTomography put(const v1::TomographyMorphology& morphology, const std::string& client);
  // Newest first.
  std::vector<v1::StoredTomography> list(const TomographyFilter& filter);

 private:
  Database& db_;
};

}  // namespace meniscus::storage
