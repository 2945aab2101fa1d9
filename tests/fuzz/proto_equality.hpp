#pragma once
// Whether two messages hold the same values, a NaN equal to a NaN (the JSON mapping writes one as
// "NaN" and reads it back, and a round trip must not count it as a change).
#include <google/protobuf/message.h>
#include <google/protobuf/util/field_comparator.h>
#include <google/protobuf/util/message_differencer.h>

namespace meniscus::fuzz {

inline bool same_message(const google::protobuf::Message& a, const google::protobuf::Message& b) {
  google::protobuf::util::DefaultFieldComparator comparator;
  comparator.set_treat_nan_as_equal(true);
  google::protobuf::util::MessageDifferencer differencer;
  differencer.set_field_comparator(&comparator);
  return differencer.Compare(a, b);
}

}  // namespace meniscus::fuzz
