#include "server/store/telemetry_fields.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>

namespace hamr::server::store {

// A single pass over one line, with nlohmann's JSON rules (RFC 8259 plus a
// leading UTF-8 BOM and a NUL byte ending the input; no comments): strings
// must be valid UTF-8 and are unescaped, integers that overflow int64/uint64
// become reals, a real beyond a double's range is an error, nesting has no
// depth limit (containers are tracked in a reused stack, not by recursion).
class TelemetryFields::Scanner {
 public:
  Scanner(TelemetryFields& out, std::string_view line)
      : out_(out), at_(line.data()), end_(line.data() + line.size()) {}

  Shape scan() {
    if (end_ - at_ >= 1 && byte(*at_) == 0xEF) {
      if (end_ - at_ < 3 || byte(at_[1]) != 0xBB || byte(at_[2]) != 0xBF) return Shape::NotJson;
      at_ += 3;
    }
    skip_space();
    Shape shape = Shape::NotAnObject;
    if (at_ < end_ && *at_ == '{') {
      if (!object()) return Shape::NotJson;
      shape = Shape::Object;
    } else if (!skip_value()) {
      return Shape::NotJson;
    }
    skip_space();
    // nlohmann takes a NUL byte for the end of the input.
    if (at_ != end_ && *at_ != '\0') return Shape::NotJson;
    return shape;
  }

 private:
  static unsigned byte(char c) { return static_cast<unsigned char>(c); }

  void skip_space() {
    while (at_ < end_ && (*at_ == ' ' || *at_ == '\t' || *at_ == '\n' || *at_ == '\r')) ++at_;
  }

  bool consume(char c) {
    skip_space();
    if (at_ < end_ && *at_ == c) {
      ++at_;
      return true;
    }
    return false;
  }

  // The top-level object, at its '{': every member becomes a field.
  bool object() {
    ++at_;
    if (consume('}')) return true;
    do {
      skip_space();
      const std::size_t key_offset = out_.text_.size();
      if (!string_into(out_.text_)) return false;
      const std::size_t key_size = out_.text_.size() - key_offset;
      if (!consume(':')) return false;
      skip_space();
      out_.fields_.emplace_back();
      out_.spans_.push_back(Span{.key_offset = key_offset, .key_size = key_size});
      if (!member(out_.fields_.back(), out_.spans_.back())) return false;
    } while (consume(','));
    return consume('}');
  }

  bool member(Field& field, Span& span) {
    if (at_ == end_) return false;
    switch (*at_) {
      case '"':
        field.type = Type::String;
        span.text_offset = out_.text_.size();
        if (!string_into(out_.text_)) return false;
        span.text_size = out_.text_.size() - span.text_offset;
        return true;
      case '[': return array(field, span);
      case '{': field.type = Type::Object; return skip_value();
      case 't': field.type = Type::Boolean; field.boolean = true; return literal("true");
      case 'f': field.type = Type::Boolean; return literal("false");
      case 'n': field.type = Type::Null; return literal("null");
      default: return number(field);
    }
  }

  // A member's array: its compact text while it holds only integers.
  bool array(Field& field, Span& span) {
    const char* start = at_;
    field.type = Type::IntegerArray;
    span.text_offset = out_.text_.size();
    out_.text_ += '[';
    ++at_;
    if (!consume(']')) {
      do {
        skip_space();
        Field element;
        if (at_ < end_ && (*at_ == '-' || (*at_ >= '0' && *at_ <= '9'))) {
          if (!number(element)) return false;
          if (element.type == Type::Real) {
            field.type = Type::Array;
          } else if (field.type == Type::IntegerArray) {
            if (out_.text_.size() > span.text_offset + 1) out_.text_ += ',';
            append_integer(element);
          }
        } else {
          field.type = Type::Array;
          at_ = start;
          return skip_value();
        }
      } while (consume(','));
      if (!consume(']')) return false;
    }
    out_.text_ += ']';
    span.text_size = out_.text_.size() - span.text_offset;
    return true;
  }

  // An integer as nlohmann's dump() writes it (no sign on zero).
  void append_integer(const Field& element) {
    char digits[24];
    const auto end = element.type == Type::Unsigned
                         ? std::to_chars(digits, digits + sizeof digits, element.unsigned_value).ptr
                         : std::to_chars(digits, digits + sizeof digits, element.integer).ptr;
    out_.text_.append(digits, end);
  }

  bool literal(std::string_view word) {
    if (static_cast<std::size_t>(end_ - at_) < word.size() ||
        std::string_view(at_, word.size()) != word) {
      return false;
    }
    at_ += word.size();
    return true;
  }

  // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)? — integers that fit
  // int64 (negative) or uint64 are integers, everything else a real.
  bool number(Field& field) {
    const char* start = at_;
    if (at_ < end_ && *at_ == '-') ++at_;
    if (at_ == end_) return false;
    if (*at_ == '0') {
      ++at_;
    } else if (*at_ >= '1' && *at_ <= '9') {
      while (at_ < end_ && *at_ >= '0' && *at_ <= '9') ++at_;
    } else {
      return false;
    }
    bool integral = true;
    if (at_ < end_ && *at_ == '.') {
      integral = false;
      ++at_;
      if (!digits()) return false;
    }
    if (at_ < end_ && (*at_ == 'e' || *at_ == 'E')) {
      integral = false;
      ++at_;
      if (at_ < end_ && (*at_ == '+' || *at_ == '-')) ++at_;
      if (!digits()) return false;
    }
    if (integral) {
      if (*start == '-') {
        if (std::from_chars(start, at_, field.integer).ec == std::errc{}) {
          field.type = Type::Integer;
          return true;
        }
      } else {
        std::uint64_t value = 0;
        if (std::from_chars(start, at_, value).ec == std::errc{}) {
          if (value <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
            field.type = Type::Integer;
            field.integer = static_cast<std::int64_t>(value);
          } else {
            field.type = Type::Unsigned;
            field.unsigned_value = value;
          }
          return true;
        }
      }
    }
    field.type = Type::Real;
    if (std::from_chars(start, at_, field.real).ec != std::errc{}) {
      // Out of range: strtod's answer (±HUGE_VAL, or 0 / a denormal), as
      // nlohmann has it.
      const std::string text(start, at_);
      field.real = std::strtod(text.c_str(), nullptr);
    }
    // nlohmann refuses a number too large for a double ("number overflow").
    return std::isfinite(field.real);
  }

  bool digits() {
    const char* start = at_;
    while (at_ < end_ && *at_ >= '0' && *at_ <= '9') ++at_;
    return at_ != start;
  }

  // A string at its '"', unescaped and appended to `out`.
  bool string_into(std::string& out) {
    if (at_ == end_ || *at_ != '"') return false;
    ++at_;
    for (;;) {
      const char* run = at_;
      while (at_ < end_ && byte(*at_) >= 0x20 && byte(*at_) < 0x80 && *at_ != '"' &&
             *at_ != '\\') {
        ++at_;
      }
      out.append(run, at_);
      if (at_ == end_) return false;
      const unsigned c = byte(*at_);
      if (c == '"') {
        ++at_;
        return true;
      }
      if (c == '\\') {
        if (!escape(out)) return false;
      } else if (c >= 0x80) {
        if (!utf8(out)) return false;
      } else {
        return false;  // a control character
      }
    }
  }

  // One UTF-8 sequence at at_ (RFC 3629: no overlongs, no surrogates, at
  // most U+10FFFF), copied to `out`.
  bool utf8(std::string& out) {
    const unsigned lead = byte(*at_);
    int continuation = 0;
    unsigned low = 0x80;
    unsigned high = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
      continuation = 1;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      continuation = 2;
      if (lead == 0xE0) low = 0xA0;
      if (lead == 0xED) high = 0x9F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      continuation = 3;
      if (lead == 0xF0) low = 0x90;
      if (lead == 0xF4) high = 0x8F;
    } else {
      return false;
    }
    if (end_ - at_ <= continuation) return false;
    for (int i = 1; i <= continuation; ++i) {
      const unsigned next = byte(at_[i]);
      if (next < low || next > high) return false;
      low = 0x80;
      high = 0xBF;
    }
    out.append(at_, at_ + continuation + 1);
    at_ += continuation + 1;
    return true;
  }

  bool escape(std::string& out) {
    ++at_;
    if (at_ == end_) return false;
    const char c = *at_++;
    switch (c) {
      case '"': out += '"'; return true;
      case '\\': out += '\\'; return true;
      case '/': out += '/'; return true;
      case 'b': out += '\b'; return true;
      case 'f': out += '\f'; return true;
      case 'n': out += '\n'; return true;
      case 'r': out += '\r'; return true;
      case 't': out += '\t'; return true;
      case 'u': break;
      default: return false;
    }
    int code = hex4();
    if (code < 0) return false;
    if (code >= 0xD800 && code <= 0xDBFF) {
      if (end_ - at_ < 2 || at_[0] != '\\' || at_[1] != 'u') return false;
      at_ += 2;
      const int low = hex4();
      if (low < 0xDC00 || low > 0xDFFF) return false;
      code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
    } else if (code >= 0xDC00 && code <= 0xDFFF) {
      return false;
    }
    const auto point = static_cast<unsigned>(code);
    if (point < 0x80) {
      out += static_cast<char>(point);
    } else if (point < 0x800) {
      out += static_cast<char>(0xC0 | (point >> 6));
      out += static_cast<char>(0x80 | (point & 0x3F));
    } else if (point < 0x10000) {
      out += static_cast<char>(0xE0 | (point >> 12));
      out += static_cast<char>(0x80 | ((point >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (point & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (point >> 18));
      out += static_cast<char>(0x80 | ((point >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((point >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (point & 0x3F));
    }
    return true;
  }

  // Four hex digits, or -1.
  int hex4() {
    if (end_ - at_ < 4) return -1;
    int value = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = *at_++;
      value <<= 4;
      if (c >= '0' && c <= '9') {
        value |= c - '0';
      } else if (c >= 'a' && c <= 'f') {
        value |= c - 'a' + 10;
      } else if (c >= 'A' && c <= 'F') {
        value |= c - 'A' + 10;
      } else {
        return -1;
      }
    }
    return value;
  }

  // Any JSON value at at_, checked and skipped. Containers nest without
  // recursion: the stack holds the open ones ('[' or '{').
  bool skip_value() {
    auto& open = out_.open_;
    open.clear();
    for (;;) {
      skip_space();
      if (at_ == end_) return false;
      // A value.
      if (*at_ == '[' || *at_ == '{') {
        const char container = *at_++;
        if (consume(container == '[' ? ']' : '}')) {
          if (!after_value(open)) return false;
          if (open.empty()) return true;
          continue;
        }
        open.push_back(container);
        if (container == '{' && !key()) return false;
        continue;
      }
      if (!scalar()) return false;
      if (!after_value(open)) return false;
      if (open.empty()) return true;
    }
  }

  // After a value inside containers: closes finished ones and reads the
  // separator (and the next key in an object). False on bad structure.
  bool after_value(std::vector<char>& open) {
    while (!open.empty()) {
      const char container = open.back();
      if (consume(',')) return container == '[' || key();
      if (!consume(container == '[' ? ']' : '}')) return false;
      open.pop_back();
    }
    return true;
  }

  bool key() {
    skip_space();
    scratch_.clear();
    return string_into(scratch_) && consume(':');
  }

  bool scalar() {
    Field ignored;
    switch (*at_) {
      case '"': scratch_.clear(); return string_into(scratch_);
      case 't': return literal("true");
      case 'f': return literal("false");
      case 'n': return literal("null");
      default: return number(ignored);
    }
  }

  TelemetryFields& out_;
  const char* at_;
  const char* end_;
  std::string scratch_;  // strings that are skipped
};

TelemetryFields::Shape TelemetryFields::parse(std::string_view line) {
  fields_.clear();
  spans_.clear();
  text_.clear();
  const Shape shape = Scanner(*this, line).scan();
  if (shape != Shape::Object) {
    fields_.clear();
    return shape;
  }
  const std::string_view all(text_);
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const auto& span = spans_[i];
    fields_[i].key = all.substr(span.key_offset, span.key_size);
    if (fields_[i].type == Type::String || fields_[i].type == Type::IntegerArray) {
      fields_[i].text = all.substr(span.text_offset, span.text_size);
    }
  }
  return Shape::Object;
}

const TelemetryFields::Field* TelemetryFields::find(std::string_view key) const {
  for (auto it = fields_.rbegin(); it != fields_.rend(); ++it) {
    if (it->key == key) return &*it;
  }
  return nullptr;
}

}  // namespace hamr::server::store
