// Lookups in the tables of names (shadings, specular models, layouts, sides): every enumeration
// with names keeps them in one constexpr table of rows with a `key`, found by value or by key.
#pragma once

#include <string_view>

namespace eggshade {

// The row whose `member` equals `value`; the first row when none does (every enumerator has a
// row, so that is unreachable).
template <typename Table, typename Value, typename Row>
constexpr const Row& rowOf(const Table& table, Value value, Value Row::*member) {
  for (const Row& row : table)
    if (row.*member == value) return row;
  return table[0];
}

// The row whose key is `key`, or nullptr.
template <typename Table>
constexpr const auto* rowWithKey(const Table& table, std::string_view key) {
  for (const auto& row : table)
    if (key == row.key) return &row;
  return static_cast<decltype(&table[0])>(nullptr);
}

}  // namespace eggshade
