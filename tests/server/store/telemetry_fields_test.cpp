#include "server/store/telemetry_fields.hpp"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace hamr::server::store {
namespace {

using nlohmann::json;
using Shape = TelemetryFields::Shape;
using Type = TelemetryFields::Type;

TEST(TelemetryFieldsTest, ReadsTheMembersOfAFlatLine) {
  TelemetryFields fields;
  ASSERT_EQ(fields.parse(R"({"assignees":[6,-7],"cycle":32,"event":"award","own":false,)"
                         R"("utility":41.5,"from":null,"text":"a\"b\u00e9","big":18446744073709551615})"),
            Shape::Object);
  ASSERT_EQ(fields.fields().size(), 8U);
  EXPECT_EQ(fields.find("assignees")->type, Type::IntegerArray);
  EXPECT_EQ(fields.find("assignees")->text, "[6,-7]");
  EXPECT_TRUE(fields.find("cycle")->is_integer());
  EXPECT_EQ(fields.find("event")->text, "award");
  EXPECT_EQ(fields.find("own")->type, Type::Boolean);
  EXPECT_FALSE(fields.find("own")->boolean);
  EXPECT_EQ(fields.find("utility")->real, 41.5);
  EXPECT_EQ(fields.find("from")->type, Type::Null);
  EXPECT_EQ(fields.find("text")->text, "a\"b\xc3\xa9");
  EXPECT_EQ(fields.find("big")->type, Type::Unsigned);
  EXPECT_EQ(fields.find("big")->unsigned_value, 18446744073709551615U);
  EXPECT_EQ(fields.find("missing"), nullptr);
}

TEST(TelemetryFieldsTest, NestedValuesKeepOnlyTheirType) {
  TelemetryFields fields;
  ASSERT_EQ(fields.parse(R"({"a":[],"b":[1,"x"],"c":{"d":[1]},"e":[[1]],"f":[{"g":2}],"h":1})"),
            Shape::Object);
  EXPECT_EQ(fields.find("a")->type, Type::IntegerArray);
  EXPECT_EQ(fields.find("a")->text, "[]");
  EXPECT_EQ(fields.find("b")->type, Type::Array);
  EXPECT_EQ(fields.find("c")->type, Type::Object);
  EXPECT_EQ(fields.find("e")->type, Type::Array);
  EXPECT_EQ(fields.find("f")->type, Type::Array);
  EXPECT_EQ(fields.find("h")->integer + static_cast<std::int64_t>(fields.find("h")->unsigned_value),
            1);
  EXPECT_EQ(fields.find("d"), nullptr);
  EXPECT_EQ(fields.find("g"), nullptr);
}

TEST(TelemetryFieldsTest, ARepeatedKeyKeepsTheLastValueAsADomDoes) {
  TelemetryFields fields;
  ASSERT_EQ(fields.parse(R"({"cycle":1,"cycle":"two"})"), Shape::Object);
  EXPECT_EQ(fields.find("cycle")->text, "two");
}

TEST(TelemetryFieldsTest, TellsNotJsonFromNotAnObject) {
  TelemetryFields fields;
  EXPECT_EQ(fields.parse("[1,2]"), Shape::NotAnObject);
  EXPECT_EQ(fields.parse("\"text\""), Shape::NotAnObject);
  EXPECT_EQ(fields.parse("12"), Shape::NotAnObject);
  EXPECT_EQ(fields.parse("not json at all"), Shape::NotJson);
  EXPECT_EQ(fields.parse(""), Shape::NotJson);
  EXPECT_EQ(fields.parse("[1,2"), Shape::NotJson);
  EXPECT_EQ(fields.parse(R"({"a":1} x)"), Shape::NotJson);
  EXPECT_EQ(fields.parse(std::string("{\"a\":\"\xff\xfe\"}")), Shape::NotJson);
  EXPECT_TRUE(fields.fields().empty());
}

// The JSON type the fields report for a DOM value.
bool same_value(const TelemetryFields::Field& field, const json& value) {
  switch (field.type) {
    case Type::Null: return value.is_null();
    case Type::Boolean: return value.is_boolean() && value.get<bool>() == field.boolean;
    case Type::Integer:
      return value.is_number_integer() && value.get<std::int64_t>() == field.integer;
    case Type::Unsigned:
      return value.is_number_unsigned() && value.get<std::uint64_t>() == field.unsigned_value;
    case Type::Real: return value.is_number_float() && value.get<double>() == field.real;
    case Type::String: return value.is_string() && value.get<std::string>() == field.text;
    case Type::IntegerArray: return value.is_array() && value.dump() == field.text;
    case Type::Array: return value.is_array();
    case Type::Object: return value.is_object();
  }
  return false;
}

// Checks `line` against nlohmann's DOM parser: the same shape, and for an
// object the same members with the same types and values.
void expect_like_dom(TelemetryFields& fields, const std::string& line) {
  const json dom = json::parse(line, nullptr, false);
  const Shape shape = fields.parse(line);
  if (dom.is_discarded()) {
    EXPECT_EQ(shape, Shape::NotJson) << line;
    return;
  }
  if (!dom.is_object()) {
    EXPECT_EQ(shape, Shape::NotAnObject) << line;
    return;
  }
  ASSERT_EQ(shape, Shape::Object) << line;
  for (const auto& [key, value] : dom.items()) {
    const auto* field = fields.find(key);
    ASSERT_NE(field, nullptr) << key << " in " << line;
    EXPECT_TRUE(same_value(*field, value)) << key << " in " << line;
  }
  for (const auto& field : fields.fields()) {
    EXPECT_TRUE(dom.contains(std::string(field.key))) << field.key << " in " << line;
  }
}

TEST(TelemetryFieldsTest, AgreesWithTheDomParserOnEdgeCases) {
  TelemetryFields fields;
  const std::vector<std::string> lines = {
           "{}", " { } ", "\xEF\xBB\xBF{\"a\":1}", "\xEF\xBB{\"a\":1}", "{\"a\":1}\n",
           "{\"a\":-0}", "{\"a\":01}", "{\"a\":1.}", "{\"a\":.5}", "{\"a\":1e400}", "{\"a\":[1e400]}", "{\"a\":{\"b\":-1e999}}", "{\"a\":[1,2.5,3]}",
           "{\"a\":-1e-400}", "{\"a\":9223372036854775807}", "{\"a\":9223372036854775808}",
           "{\"a\":-9223372036854775809}", "{\"a\":18446744073709551616}", "{\"a\":1E+2}",
           "{\"a\":tru}", "{\"a\":nul}", "{\"a\":\"\\ud83d\\ude00\"}", "{\"a\":\"\\ud83d\"}",
           "{\"a\":\"\\ude00\"}", "{\"a\":\"\\u00\"}", "{\"a\":\"\\x\"}", "{\"a\":\"\t\"}",
           "{\"a\":\"\xc0\x80\"}", "{\"a\":\"\xed\xa0\x80\"}", "{\"a\":\"\xf4\x90\x80\x80\"}",
           "{\"a\":\"\xf0\x9f\x98\x80\"}", "{\"a\":1,}", "{,\"a\":1}", "{\"a\" 1}", "{\"a\":1 \"b\":2}",
           "{\"a\":[1,]}", "{\"a\":[,1]}", "{\"a\":[1 2]}", "{\"a\":{\"b\":}}", "{\"a\":[[[[]]]]}",
           std::string("{\"a\":1}\0{", 9), std::string("{\"a\":\"\0\"}", 9), "{'a':1}",
           "{\"a\":1}}", "{\"a\":1]", "[", "]", "nul", "true", " null ", "\"\\u0000\"",
           "{\"a\":/*c*/1}", "{\"\":1}", "{\"a\":1,\"a\":[2,3]}"};
  for (const auto& line : lines) {
    expect_like_dom(fields, line);
  }
}

TEST(TelemetryFieldsTest, AgreesWithTheDomParserOnMutatedLines) {
  const std::vector<std::string> seeds = {
      R"({"assignees":[6],"cycle":32,"event":"award","reassigned":false,"robot":4,"self":false,"task":3,"team":"HAMR"})",
      R"({"cycle":13,"decoded":true,"event":"heard","from":7,"kind":"ball_status","robot":4,"team":"HAMR","text":"dB49494949"})",
      R"({"cycle":12,"event":"utility","robot":4,"target":3,"team":"HAMR","utility":-75.25e1,"what":"task","wire":75})",
      R"({"cycle":0,"event":"play","formation":"4-4-2","goal":{"kind":"play","name":["a",1]},"robot":4,"situation":"kick_off_us","team":"H\u00c9\n"})",
  };
  const std::string alphabet = "{}[],:\"\\ -+.0123456789eEtrufalsn\x01\x7f\xc3\xa9\xff";
  std::mt19937 random(20261215);
  TelemetryFields fields;
  for (const auto& seed : seeds) {
    expect_like_dom(fields, seed);
    for (int round = 0; round < 3000; ++round) {
      std::string line = seed;
      const int edits = 1 + static_cast<int>(random() % 3);
      for (int edit = 0; edit < edits && !line.empty(); ++edit) {
        const std::size_t at = random() % line.size();
        const char c = alphabet[random() % alphabet.size()];
        switch (random() % 4) {
          case 0: line.erase(at, 1); break;
          case 1: line.insert(at, 1, c); break;
          case 2: line[at] = c; break;
          case 3: line.resize(at); break;
        }
      }
      expect_like_dom(fields, line);
      if (::testing::Test::HasFailure()) return;
    }
  }
}

}  // namespace
}  // namespace hamr::server::store
