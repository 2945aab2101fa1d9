#include "message_row.hpp"

#include <cstdint>
#include <stdexcept>

namespace meniscus::storage {
namespace {

using google::protobuf::FieldDescriptor;

[[noreturn]] void unsupported(const FieldDescriptor& field) {
  throw std::logic_error("no column type for the field " + field.full_name());
}

}  // namespace

std::string field_names(const google::protobuf::Descriptor& message) {
  std::string names;
  for (int i = 0; i < message.field_count(); ++i)
    (names += i == 0 ? "" : ", ") += message.field(i)->name();
  return names;
}

void bind_fields(Statement& statement, int first_index, const google::protobuf::Message& message) {
  const auto& descriptor = *message.GetDescriptor();
  const auto& reflection = *message.GetReflection();
  for (int i = 0; i < descriptor.field_count(); ++i) {
    const FieldDescriptor& field = *descriptor.field(i);
    const int index = first_index + i;
    if (field.has_presence() && !reflection.HasField(message, &field)) {
      statement.bind(index, std::nullopt);
      continue;
    }
    switch (field.cpp_type()) {
      case FieldDescriptor::CPPTYPE_DOUBLE:
        statement.bind(index, reflection.GetDouble(message, &field));
        break;
      case FieldDescriptor::CPPTYPE_UINT32:
        statement.bind(index, reflection.GetUInt32(message, &field));
        break;
      case FieldDescriptor::CPPTYPE_UINT64:
        statement.bind(index, reflection.GetUInt64(message, &field));
        break;
      default:
        unsupported(field);
    }
  }
}

void read_fields(const Statement& statement, int first_column, google::protobuf::Message& message) {
  const auto& descriptor = *message.GetDescriptor();
  const auto& reflection = *message.GetReflection();
  for (int i = 0; i < descriptor.field_count(); ++i) {
    const FieldDescriptor& field = *descriptor.field(i);
    const int column = first_column + i;
    if (field.has_presence() && statement.column_is_null(column)) continue;
    switch (field.cpp_type()) {
      case FieldDescriptor::CPPTYPE_DOUBLE:
        reflection.SetDouble(&message, &field, statement.column_double(column));
        break;
      case FieldDescriptor::CPPTYPE_UINT32:
        reflection.SetUInt32(&message, &field,
                             static_cast<std::uint32_t>(statement.column_int(column)));
        break;
      case FieldDescriptor::CPPTYPE_UINT64:
        reflection.SetUInt64(&message, &field,
                             static_cast<std::uint64_t>(statement.column_int(column)));
        break;
      default:
        unsupported(field);
    }
  }
}

}  // namespace meniscus::storage
