#include "query_fields.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>

#include "../refusal.hpp"

namespace meniscus::daemon {
namespace {

using google::protobuf::FieldDescriptor;

[[noreturn]] void refuse(const std::string& name, const std::string& message) {
  throw Refusal(v1::Error::INVALID_ARGUMENT, name + ": " + message, name);
}

template <typename Number>
Number parse_number(const std::string& name, std::string_view text, const char* expected) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    refuse(name, std::string("expected ") + expected + ", got '" + std::string(text) + "'");
  return value;
}

// "running" or "JOB_STATE_RUNNING" for JobState's JOB_STATE_RUNNING.
const google::protobuf::EnumValueDescriptor* find_enum_value(
    const google::protobuf::EnumDescriptor& type, std::string_view text) {
  std::string upper(text);
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  for (int i = 0; i < type.value_count(); ++i) {
    const auto* value = type.value(i);
    const std::string& full = value->name();
    if (full == upper) return value;
    if (full.size() > upper.size() &&
        full.compare(full.size() - upper.size(), upper.size(), upper) == 0 &&
        full[full.size() - upper.size() - 1] == '_')
      return value;
  }
  return nullptr;
}

std::string enum_choices(const google::protobuf::EnumDescriptor& type) {
  std::string text;
  for (int i = 1; i < type.value_count(); ++i) {  // value 0 is the proto3 "unspecified"
    std::string name = type.value(i)->name();
    const auto underscore = name.rfind('_');
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    text += (i == 1 ? "" : ", ") + name.substr(underscore + 1);
  }
  return text;
}

// Protobuf's text format reads numbers and booleans, whole and in range; what it says is left
// for the Refusal to say instead.
class QuietErrors : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int, google::protobuf::io::ColumnNumber, const std::string&) override {}
};

const char* expected_value(const FieldDescriptor& field) {
  switch (field.cpp_type()) {
    case FieldDescriptor::CPPTYPE_BOOL:
      return "true or false";
    case FieldDescriptor::CPPTYPE_INT32:
    case FieldDescriptor::CPPTYPE_INT64:
      return "an integer";
    case FieldDescriptor::CPPTYPE_UINT32:
    case FieldDescriptor::CPPTYPE_UINT64:
      return "a whole number";
    default:
      return "a number";
  }
}

void set_one(google::protobuf::Message& message, const FieldDescriptor& field,
             std::string_view text) {
  const auto& reflection = *message.GetReflection();
  const std::string& name = field.name();
  const bool repeated = field.is_repeated();
  if (field.cpp_type() == FieldDescriptor::CPPTYPE_STRING) {
    repeated ? reflection.AddString(&message, &field, std::string(text))
             : reflection.SetString(&message, &field, std::string(text));
    return;
  }
  if (field.cpp_type() == FieldDescriptor::CPPTYPE_ENUM) {
    const auto* value = find_enum_value(*field.enum_type(), text);
    if (value == nullptr || value->number() == 0)
      refuse(name, "expected one of " + enum_choices(*field.enum_type()) + ", got '" +
                       std::string(text) + "'");
    repeated ? reflection.AddEnum(&message, &field, value)
             : reflection.SetEnum(&message, &field, value);
    return;
  }
  if (field.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) refuse(name, "not a query parameter");
  google::protobuf::TextFormat::Parser parser;
  QuietErrors errors;
  parser.RecordErrorsTo(&errors);
  if (text.empty() || !parser.ParseFieldValueFromString(std::string(text), &field, &message))
    refuse(name,
           std::string("expected ") + expected_value(field) + ", got '" + std::string(text) + "'");
  if (field.cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE) {
    const double value = repeated ? reflection.GetRepeatedDouble(
                                        message, &field, reflection.FieldSize(message, &field) - 1)
                                  : reflection.GetDouble(message, &field);
    if (!std::isfinite(value))
      refuse(name, "expected a finite number, got '" + std::string(text) + "'");
  }
}

}  // namespace

std::uint64_t parse_unsigned(const std::string& name, std::string_view text) {
  return parse_number<std::uint64_t>(name, text, "a whole number");
}

double parse_finite(const std::string& name, std::string_view text) {
  const double value = parse_number<double>(name, text, "a number");
  if (!std::isfinite(value))
    refuse(name, "expected a finite number, got '" + std::string(text) + "'");
  return value;
}

void set_field_from_text(google::protobuf::Message& message, const std::string& name,
                         std::string_view text) {
  const FieldDescriptor* field = message.GetDescriptor()->FindFieldByName(name);
  if (field == nullptr) {
    std::string known;
    for (int i = 0; i < message.GetDescriptor()->field_count(); ++i)
      known += (i == 0 ? "" : ", ") + message.GetDescriptor()->field(i)->name();
    refuse(name, "unknown parameter" + (known.empty() ? std::string() : " (known: " + known + ")"));
  }
  if (!field->is_repeated()) {
    set_one(message, *field, text);
    return;
  }
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    set_one(message, *field, text.substr(start, comma - start));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

void set_fields_from_query(google::protobuf::Message& message, const QueryParams& params,
                           std::initializer_list<std::string_view> skipped) {
  std::set<std::string> seen;
  for (const auto& [name, value] : params) {
    if (std::find(skipped.begin(), skipped.end(), name) != skipped.end()) continue;
    const FieldDescriptor* field = message.GetDescriptor()->FindFieldByName(name);
    if (field != nullptr && !field->is_repeated() && !seen.insert(name).second)
      refuse(name, "given twice");
    set_field_from_text(message, name, value);
  }
}

}  // namespace meniscus::daemon
