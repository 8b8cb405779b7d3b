#include "server/store/bulk_insert.hpp"

#include <bit>

#include <SQLiteCpp/Statement.h>

namespace hamr::server::store {

BulkInsert::BulkInsert(std::string_view table, std::initializer_list<std::string_view> columns)
    : columns_(columns.size()) {
  head_ = "INSERT INTO ";
  head_ += table;
  head_ += " (";
  bool first = true;
  for (const auto column : columns) {
    if (!first) head_ += ", ";
    first = false;
    head_ += column;
  }
  head_ += ") VALUES ";
}

const std::string& BulkInsert::sql(std::size_t rows) {
  auto& text = sql_[static_cast<std::size_t>(std::countr_zero(rows))];
  if (text.empty()) {
    std::string row = "(";
    for (std::size_t column = 0; column < columns_; ++column) row += column == 0 ? "?" : ", ?";
    row += ")";
    text = head_;
    for (std::size_t i = 0; i < rows; ++i) {
      if (i > 0) text += ", ";
      text += row;
    }
  }
  return text;
}

BulkInsert::Value& BulkInsert::next() {
  if (used_ == values_.size()) values_.emplace_back();
  return values_[used_++];
}

void BulkInsert::bind(SQLite::Statement& statement, std::size_t first_row,
                      std::size_t rows) const {
  const std::size_t first = first_row * columns_;
  for (std::size_t i = 0; i < rows * columns_; ++i) {
    const Value& value = values_[first + i];
    const int index = static_cast<int>(i) + 1;
    switch (value.kind) {
      case Value::Kind::Null: statement.bind(index); break;
      case Value::Kind::Integer: statement.bind(index, value.integer); break;
      case Value::Kind::Real: statement.bind(index, value.real); break;
      // The text stays in values_ until the statement has run.
      case Value::Kind::Text: statement.bindNoCopy(index, value.text); break;
    }
  }
}

void BulkInsert::write(Database& db) {
  const std::size_t total = rows();
  std::size_t row = 0;
  try {
    // Whole statements of kRowsPerStatement rows, then the rest as a sum of
    // powers of two (at most one statement each), all prepared once.
    for (std::size_t chunk = kRowsPerStatement; chunk > 0; chunk /= 2) {
      while (total - row >= chunk) {
        auto& statement = db.statement(sql(chunk));
        bind(statement, row, chunk);
        statement.exec();
        row += chunk;
      }
    }
  } catch (...) {
    used_ = 0;
    throw;
  }
  used_ = 0;
}

}  // namespace hamr::server::store
