#pragma once
// Tables whose columns are a message's fields in the message's order (simulation_samples holds
// SeriesPoint, derived_samples RunSeriesPoint): the column list, the bindings and the read-back
// come from the message's descriptor rather than from a second list of its fields.
#include <google/protobuf/message.h>

#include <string>

#include "meniscus/storage/database.hpp"

namespace meniscus::storage {

// "a, b, c": the field names of `message`, for a column list named as the message's fields.
std::string field_names(const google::protobuf::Descriptor& message);

// Binds the fields to the parameters first_index, first_index + 1, ...; an unset optional field
// binds NULL.
void bind_fields(Statement& statement, int first_index, const google::protobuf::Message& message);

// Sets the fields from the columns first_column, first_column + 1, ...; a NULL column leaves an
// optional field unset (and reads as 0 into any other).
void read_fields(const Statement& statement, int first_column, google::protobuf::Message& message);

}  // namespace meniscus::storage
