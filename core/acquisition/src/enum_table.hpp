#pragma once
// Constant tables that pair the values of an enumeration with a name, a unit or a dimension.
#include <cstddef>
#include <optional>
#include <utility>

namespace meniscus::acquisition {

// The value `table` pairs with `key`; nullopt when no row has that key.
template <typename Key, typename Value, std::size_t N>
constexpr std::optional<Value> lookup(const std::pair<Key, Value> (&table)[N], const Key& key) {
  for (const auto& [row_key, value] : table) {
    if (row_key == key) return value;
  }
  return std::nullopt;
}

}  // namespace meniscus::acquisition
