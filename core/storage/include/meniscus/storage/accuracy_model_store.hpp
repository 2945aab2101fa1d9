#pragma once
// Typed access to the cost and error models (table accuracy_models): save, the active one (the
// newest), list. Same conventions as JobStore: writes on the writer thread, reads on a
// connection of their own.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/storage/database.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::storage {

struct NewAccuracyModel {
  std::string request_id;  // empty: no idempotence (every save stores a row)
  std::string client;
  std::string name;
  std::string origin;
  std::vector<std::string> fitted_on;
  v1::CostAndErrorModel model;
};

struct SavedAccuracyModel {
  v1::StoredAccuracyModel stored;
  bool duplicate = false;  // the request_id had already stored this row
};

class AccuracyModelStore {
 public:
  explicit AccuracyModelStore(Database& db) : db_(db) {}

  // Idempotent on a non-empty request_id: a second save returns the first row unchanged.
  SavedAccuracyModel save(const NewAccuracyModel& model);

  // The newest model: the one accuracy-targeted scenes are resolved with. nullopt: none stored
  // (the shipped default applies).
  std::optional<v1::StoredAccuracyModel> active();
  std::optional<v1::StoredAccuracyModel> find(std::uint64_t model_id);
  // Newest first; the first is marked active.
  std::vector<v1::StoredAccuracyModel> list(std::uint32_t limit);

 private:
  Database& db_;
};

}  // namespace meniscus::storage
