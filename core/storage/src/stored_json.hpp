#pragma once
// The JSON columns (summary_json, model_json, comparison_json, ...): one message each, written
// with proto::to_json and read back here.
#include <sqlite3.h>

#include <string>

#include "meniscus/proto/json.hpp"
#include "meniscus/storage/database.hpp"

namespace meniscus::storage {

// The message in a JSON column; fields written by a newer build are skipped. Throws StorageError
// (SQLITE_CORRUPT) that starts with `what` when the text is not such a message.
template <class Message>
Message stored_message(const std::string& json, const char* what) {
  Message message;
  const auto status = proto::from_json(json, message, proto::UnknownFields::kIgnored);
  if (!status.ok())
    throw StorageError(SQLITE_CORRUPT, std::string(what) + ": " + status.ToString());
  return message;
}

}  // namespace meniscus::storage
