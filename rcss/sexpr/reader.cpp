#include "rcss/sexpr/reader.hpp"

#include <utility>

namespace hamr::rcss::sexpr {

tl::expected<std::vector<Value>, ReadError> read_all(std::string_view text,
                                                     const ReadLimits& limits) {
  Document document;
  if (auto read = document.read_all(text, limits); !read) {
    return tl::unexpected(std::move(read.error()));
  }
  std::vector<Value> values;
  values.reserve(document.root_count());
  for (std::size_t i = 0; i < document.root_count(); ++i) {
    values.push_back(document.root(i).to_value());
  }
  return values;
}

tl::expected<Value, ReadError> read_one(std::string_view text, const ReadLimits& limits) {
  Document document;
  auto node = document.read_one(text, limits);
  if (!node) {
    return tl::unexpected(std::move(node.error()));
  }
  return node->to_value();
}

}  // namespace hamr::rcss::sexpr
