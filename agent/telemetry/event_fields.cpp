#include "agent/telemetry/event_fields.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace hamr::agent::telemetry {
namespace {

// Bytes nlohmann writes unchanged: printable ASCII other than `"` and `\`.
bool plain(char c) { return c >= 0x20 && c <= 0x7e && c != '"' && c != '\\'; }

// Telemetry events have about ten fields; larger objects take the heap.
constexpr std::size_t kInlineFields = 24;

}  // namespace

void append_json_string(std::string& out, std::string_view text) {
  if (std::all_of(text.begin(), text.end(), plain)) {
    out += '"';
    out += text;
    out += '"';
    return;
  }
  // Control characters, quotes, non-ASCII or invalid UTF-8: nlohmann's own
  // escaping, so that the bytes stay exactly what it writes.
  out += nlohmann::json(std::string(text))
             .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void FieldValue::append_json(std::string& out) const {
  switch (kind_) {
    case Kind::Signed:
      fmt::format_to(std::back_inserter(out), "{}", signed_);
      return;
    case Kind::Unsigned:
      fmt::format_to(std::back_inserter(out), "{}", unsigned_);
      return;
    case Kind::Real: {
      if (!std::isfinite(real_)) {
        out += "null";
        return;
      }
      // nlohmann's serializer writes reals with exactly this routine.
      std::array<char, 64> buffer{};
      char* end = nlohmann::detail::to_chars(buffer.data(), buffer.data() + buffer.size(), real_);
      out.append(buffer.data(), end);
      return;
    }
    case Kind::Boolean:
      out += boolean_ ? "true" : "false";
      return;
    case Kind::Null:
      out += "null";
      return;
    case Kind::String:
      append_json_string(out, text_);
      return;
    case Kind::Object:
      append_json_object(out, object_);
      return;
  }
}

void append_json_object(std::string& out, std::span<const Field> first,
                        std::span<const Field> second) {
  const std::size_t count = first.size() + second.size();
  std::array<const Field*, kInlineFields> inline_order{};
  std::vector<const Field*> heap_order;
  std::span<const Field*> order(inline_order.data(), count);
  if (count > kInlineFields) {
    heap_order.resize(count);
    order = heap_order;
  }
  std::size_t n = 0;
  for (const Field& field : first) {
    order[n++] = &field;
  }
  for (const Field& field : second) {
    order[n++] = &field;
  }
  // Stable, so that of equal keys the first given stays first.
  std::stable_sort(order.begin(), order.end(),
                   [](const Field* a, const Field* b) { return a->key < b->key; });
  out += '{';
  const Field* previous = nullptr;
  for (const Field* field : order) {
    if (previous != nullptr && previous->key == field->key) {
      continue;
    }
    if (previous != nullptr) {
      out += ',';
    }
    append_json_string(out, field->key);
    out += ':';
    field->value.append_json(out);
    previous = field;
  }
  out += '}';
}

}  // namespace hamr::agent::telemetry
