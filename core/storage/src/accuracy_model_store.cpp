#include "meniscus/storage/accuracy_model_store.hpp"

#include <sqlite3.h>

#include <sstream>

#include "meniscus/storage/job_store.hpp"
#include "stored_json.hpp"

namespace meniscus::storage {
namespace {

constexpr std::string_view kSelect =
    "SELECT model_id, name, origin, fitted_on, client, created_unix_ms, model_json, "
    "model_id = (SELECT max(model_id) FROM accuracy_models) FROM accuracy_models ";

// Scene paths hold no newline (the daemon refuses control characters), so one per line is safe.
std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

v1::StoredAccuracyModel read_model(const Statement& row) {
  v1::StoredAccuracyModel m;
  m.set_id(static_cast<std::uint64_t>(row.column_int(0)));
  m.set_name(row.column_text(1));
  m.set_origin(row.column_text(2));
  std::istringstream fitted_on(row.column_text(3));
  for (std::string line; std::getline(fitted_on, line);) m.add_fitted_on(line);
  m.set_client(row.column_text(4));
  m.set_created_unix_ms(row.column_int(5));
  *m.mutable_model() = stored_message<v1::CostAndErrorModel>(row.column_text(6), "stored model");
  m.set_active(row.column_int(7) != 0);
  return m;
}

}  // namespace

SavedAccuracyModel AccuracyModelStore::save(const NewAccuracyModel& model) {
  Transaction transaction(db_);
  const std::optional<std::string> request_id =
      model.request_id.empty() ? std::nullopt : std::optional(model.request_id);
  db_.prepare(
         "INSERT INTO accuracy_models (request_id, name, origin, fitted_on, client, model_json, "
         "created_unix_ms) VALUES (?, ?, ?, ?, ?, ?, ?) ON CONFLICT (request_id) DO NOTHING")
      .bind_all(request_id, model.name, model.origin, join_lines(model.fitted_on), model.client,
                proto::to_json(model.model), now_unix_ms())
      .run();
  SavedAccuracyModel saved;
  std::optional<v1::StoredAccuracyModel> row;
  if (db_.changes() == 0) {
    Statement existing = db_.prepare(std::string(kSelect) + "WHERE request_id = ?");
    existing.bind(1, model.request_id);
    if (!existing.step()) throw StorageError(SQLITE_INTERNAL, "save model: conflict without a row");
    row = read_model(existing);
    saved.duplicate = true;
  } else {
    row = find(static_cast<std::uint64_t>(db_.last_insert_rowid()));
    if (!row) throw StorageError(SQLITE_INTERNAL, "save model: the new row is missing");
  }
  transaction.commit();
  saved.stored = *std::move(row);
  return saved;
}

std::optional<v1::StoredAccuracyModel> AccuracyModelStore::active() {
  Statement statement = db_.prepare(std::string(kSelect) + "ORDER BY model_id DESC LIMIT 1");
  if (!statement.step()) return std::nullopt;
  return read_model(statement);
}

std::optional<v1::StoredAccuracyModel> AccuracyModelStore::find(std::uint64_t model_id) {
  Statement statement = db_.prepare(std::string(kSelect) + "WHERE model_id = ?");
  statement.bind(1, model_id);
  if (!statement.step()) return std::nullopt;
  return read_model(statement);
}

std::vector<v1::StoredAccuracyModel> AccuracyModelStore::list(std::uint32_t limit) {
  Statement statement = db_.prepare(std::string(kSelect) + "ORDER BY model_id DESC LIMIT ?");
  statement.bind(1, limit);
  std::vector<v1::StoredAccuracyModel> models;
  while (statement.step()) models.push_back(read_model(statement));
  return models;
}

}  // namespace meniscus::storage
