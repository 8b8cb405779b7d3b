#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "server/store/database.hpp"

namespace hamr::server::store {

// Rows for one table, gathered in memory and inserted with multi-row
// statements (INSERT ... VALUES (...), (...), ...; up to kRowsPerStatement
// rows a statement), in the order they were added. One statement per row
// costs SQLite a program start, cursor opens and a statement journal every
// time; one per 64 rows pays that once for all of them.
//
// The rows get their ids (INTEGER PRIMARY KEY) when write() runs, in the
// order added, so a table that is only ever filled through one BulkInsert
// keeps its insertion order. Values are copied in; their buffers are reused,
// so a steady stream of rows allocates nothing.
//
// Not thread-safe; owned by the writer thread's Recorder. write() uses the
// statements of the Database it is given.
class BulkInsert {
 public:
  static constexpr std::size_t kRowsPerStatement = 64;

  // Rows of `table` with these `columns`, in the order add() takes values.
  BulkInsert(std::string_view table, std::initializer_list<std::string_view> columns);

  // Appends one row. `values` in column order: integers, doubles, text
  // (std::string_view or anything convertible), or std::optional of one of
  // those (nullopt is NULL).
  template <class... Values>
  void add(const Values&... values) {
    static_assert(sizeof...(Values) > 0);
    (push(values), ...);
  }

  // Forgets the rows gathered.
  void clear() { used_ = 0; }

  [[nodiscard]] std::size_t rows() const { return used_ / columns_; }
  [[nodiscard]] bool empty() const { return used_ == 0; }

  // Inserts every row gathered, in order, and forgets them — also when it
  // throws (SQLite::Exception: the rows not yet inserted are lost, and the
  // caller's transaction should not be committed).
  void write(Database& db);

 private:
  struct Value {
    enum class Kind { Null, Integer, Real, Text } kind = Kind::Null;
    std::int64_t integer = 0;
    double real = 0.0;
    std::string text;
  };

  // The statement text for `rows` rows (rows a power of two up to
  // kRowsPerStatement), built once.
  const std::string& sql(std::size_t rows);
  Value& next();
  void bind(SQLite::Statement& statement, std::size_t first_row, std::size_t rows) const;

  template <class T>
  void push(const std::optional<T>& value) {
    if (value) {
      push(*value);
    } else {
      next().kind = Value::Kind::Null;
    }
  }
  template <class T>
  void push(const T& value) {
    Value& slot = next();
    if constexpr (std::is_same_v<T, bool>) {
      slot.kind = Value::Kind::Integer;
      slot.integer = value ? 1 : 0;
    } else if constexpr (std::is_integral_v<T>) {
      slot.kind = Value::Kind::Integer;
      slot.integer = static_cast<std::int64_t>(value);
    } else if constexpr (std::is_floating_point_v<T>) {
      slot.kind = Value::Kind::Real;
      slot.real = static_cast<double>(value);
    } else {
      slot.kind = Value::Kind::Text;
      slot.text.assign(std::string_view(value));
    }
  }

  static constexpr std::size_t kStatementSizes = 7;  // 64, 32, ..., 1 rows
  static_assert(std::size_t{1} << (kStatementSizes - 1) == kRowsPerStatement);

  std::string head_;  // "INSERT INTO table (columns) VALUES "
  std::size_t columns_ = 0;
  std::array<std::string, kStatementSizes> sql_;
  std::vector<Value> values_;  // rows × columns; [used_, size()) are spare buffers
  std::size_t used_ = 0;
};

}  // namespace hamr::server::store
