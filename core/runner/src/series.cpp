#include "meniscus/runner/series.hpp"

#include <stdexcept>
#include <string>

namespace meniscus::runner {
namespace {

// SeriesPoint's field of each column; throws std::logic_error when the message and the record
// disagree (a field added to one of them only, or in another order).
const std::array<const google::protobuf::FieldDescriptor*, kSeriesColumns.size()>&
series_point_fields() {
  static const auto fields = [] {
    const google::protobuf::Descriptor& message = *v1::SeriesPoint::descriptor();
    if (message.field_count() != static_cast<int>(kSeriesColumns.size()) + 1 ||
        message.field(0)->name() != "seq")
      throw std::logic_error("SeriesPoint is not seq followed by the series columns");
    std::array<const google::protobuf::FieldDescriptor*, kSeriesColumns.size()> found{};
    for (std::size_t k = 0; k < kSeriesColumns.size(); ++k) {
      const auto* field = message.field(static_cast<int>(k) + 1);
      if (field->name() != kSeriesColumns[k].name ||
          field->cpp_type() != google::protobuf::FieldDescriptor::CPPTYPE_DOUBLE)
        throw std::logic_error("SeriesPoint field " + field->name() + " is not the series column " +
                               std::string(kSeriesColumns[k].name));
      found[k] = field;
    }
    return found;
  }();
  return fields;
}

}  // namespace

v1::SeriesPoint to_series_point(const SeriesRow& row, std::uint32_t seq) {
  v1::SeriesPoint point;
  point.set_seq(seq);
  const auto& fields = series_point_fields();
  const auto* reflection = point.GetReflection();
  for (std::size_t k = 0; k < kSeriesColumns.size(); ++k)
    reflection->SetDouble(&point, fields[k], row.*kSeriesColumns[k].value);
  return point;
}

SeriesRow series_row(const v1::SeriesPoint& point) {
  SeriesRow row;
  const auto& fields = series_point_fields();
  const auto* reflection = point.GetReflection();
  for (std::size_t k = 0; k < kSeriesColumns.size(); ++k)
    row.*kSeriesColumns[k].value = reflection->GetDouble(point, fields[k]);
  return row;
}

}  // namespace meniscus::runner
