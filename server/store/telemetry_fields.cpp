#include "server/store/telemetry_fields.hpp"

#include <charconv>

#include <nlohmann/json.hpp>

namespace hamr::server::store {

// nlohmann's SAX events for one line, turned into the fields of the
// top-level object. Depth 0 is outside every value, 1 inside the top-level
// object, 2 inside a member's array or object.
class TelemetryFields::Sax {
 public:
  using json = nlohmann::json;

  explicit Sax(TelemetryFields& out) : out_(out) {}

  [[nodiscard]] Shape shape() const { return shape_; }

  bool null() { return scalar(Type::Null); }

  bool boolean(bool value) {
    if (Field* field = member(Type::Boolean)) {
      field->boolean = value;
    } else {
      array_other();
    }
    return true;
  }

  bool number_integer(json::number_integer_t value) {
    if (Field* field = member(Type::Integer)) {
      field->integer = value;
    } else {
      array_integer(value);
    }
    return true;
  }

  bool number_unsigned(json::number_unsigned_t value) {
    if (Field* field = member(Type::Unsigned)) {
      field->unsigned_value = value;
    } else {
      array_integer(value);
    }
    return true;
  }

  bool number_float(json::number_float_t value, const json::string_t& /*text*/) {
    if (Field* field = member(Type::Real)) {
      field->real = value;
    } else {
      array_other();
    }
    return true;
  }

  bool string(json::string_t& value) {
    if (member(Type::String)) {
      out_.spans_.back().text_offset = out_.text_.size();
      out_.spans_.back().text_size = value.size();
      out_.text_ += value;
    } else {
      array_other();
    }
    return true;
  }

  // Only binary formats (CBOR, ...) produce these; JSON text never does.
  bool binary(json::binary_t& /*value*/) { return scalar(Type::Array); }

  bool start_object(std::size_t /*elements*/) {
    if (depth_ == 0) {
      shape_ = Shape::Object;
    } else if (!member(Type::Object)) {
      array_other();
    }
    ++depth_;
    return true;
  }

  bool key(json::string_t& name) {
    if (depth_ == 1) {
      key_offset_ = out_.text_.size();
      key_size_ = name.size();
      out_.text_ += name;
    }
    return true;
  }

  bool end_object() {
    --depth_;
    return true;
  }

  bool start_array(std::size_t /*elements*/) {
    if (depth_ == 0) {
      shape_ = Shape::NotAnObject;
    } else if (member(Type::IntegerArray)) {
      array_ = &out_.fields_.back();
      array_empty_ = true;
      out_.spans_.back().text_offset = out_.text_.size();
      out_.text_ += '[';
    } else {
      array_other();
    }
    ++depth_;
    return true;
  }

  bool end_array() {
    --depth_;
    if (depth_ == 1 && array_ != nullptr) {
      if (array_->type == Type::IntegerArray) {
        out_.text_ += ']';
        out_.spans_.back().text_size = out_.text_.size() - out_.spans_.back().text_offset;
      }
      array_ = nullptr;
    }
    return true;
  }

  bool parse_error(std::size_t /*position*/, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& /*error*/) {
    shape_ = Shape::NotJson;
    return false;
  }

 private:
  // A scalar value event: a member's value at depth 1, an array element at
  // depth 2, or the whole line at depth 0.
  bool scalar(Type type) {
    if (!member(type)) array_other();
    return true;
  }

  // Starts the field of the key just read, if this value is a member of the
  // top-level object; nullptr otherwise.
  Field* member(Type type) {
    if (depth_ == 0) {
      shape_ = Shape::NotAnObject;
      return nullptr;
    }
    if (depth_ != 1 || shape_ != Shape::Object) return nullptr;
    out_.fields_.push_back(Field{.type = type});
    out_.spans_.push_back(Span{.key_offset = key_offset_, .key_size = key_size_});
    return &out_.fields_.back();
  }

  // An integer inside a member's array: appended to its compact text.
  template <class Integer>
  void array_integer(Integer value) {
    if (depth_ != 2 || array_ == nullptr || array_->type != Type::IntegerArray) return;
    if (!array_empty_) out_.text_ += ',';
    array_empty_ = false;
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
    out_.text_.append(digits, end);
  }

  // Anything but an integer inside a member's array: not an IntegerArray.
  void array_other() {
    if (array_ != nullptr) array_->type = Type::Array;
  }

  TelemetryFields& out_;
  Shape shape_ = Shape::NotAnObject;
  int depth_ = 0;
  std::size_t key_offset_ = 0;
  std::size_t key_size_ = 0;
  Field* array_ = nullptr;  // the member whose array is being read
  bool array_empty_ = true;
};

TelemetryFields::Shape TelemetryFields::parse(std::string_view line) {
  fields_.clear();
  spans_.clear();
  text_.clear();
  Sax sax(*this);
  if (!nlohmann::json::sax_parse(line.begin(), line.end(), &sax)) return Shape::NotJson;
  if (sax.shape() != Shape::Object) {
    fields_.clear();
    return sax.shape();
  }
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const auto& span = spans_[i];
    const std::string_view all(text_);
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
