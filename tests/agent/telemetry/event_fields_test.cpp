#include "agent/telemetry/event_fields.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace hamr::agent::telemetry {
namespace {

using nlohmann::json;

std::string nlohmann_dump(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string rendered(const FieldValue& value) {
  std::string out;
  value.append_json(out);
  return out;
}

TEST(EventFieldsTest, RealsAreWrittenAsNlohmannWritesThem) {
  const double reals[] = {0.0,
                          -0.0,
                          75.0,
                          -3.5,
                          79.99993907670162,
                          0.1,
                          1e-7,
                          1.5e-5,
                          123456789012345.0,
                          1e15,
                          1e16,
                          1e21,
                          -2.2250738585072014e-308,
                          std::numeric_limits<double>::max(),
                          std::numeric_limits<double>::denorm_min(),
                          std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};
  for (const double real : reals) {
    EXPECT_EQ(rendered(real), nlohmann_dump(json(real))) << real;
  }
  EXPECT_EQ(rendered(75.0), "75.0");
  EXPECT_EQ(rendered(std::numeric_limits<double>::quiet_NaN()), "null");
}

TEST(EventFieldsTest, IntegersBooleansAndNullAreWrittenAsNlohmannWritesThem) {
  EXPECT_EQ(rendered(0), nlohmann_dump(json(0)));
  EXPECT_EQ(rendered(-17), "-17");
  EXPECT_EQ(rendered(std::numeric_limits<std::int64_t>::min()),
            nlohmann_dump(json(std::numeric_limits<std::int64_t>::min())));
  EXPECT_EQ(rendered(std::numeric_limits<std::uint64_t>::max()),
            nlohmann_dump(json(std::numeric_limits<std::uint64_t>::max())));
  EXPECT_EQ(rendered(true), "true");
  EXPECT_EQ(rendered(false), "false");
  EXPECT_EQ(rendered(nullptr), "null");
  EXPECT_EQ(rendered(FieldValue()), "null");
}

TEST(EventFieldsTest, StringsAreEscapedAsNlohmannEscapesThem) {
  const std::vector<std::string> texts = {
      "",
      "eBj403-33",
      "say \"hi\"",
      "back\\slash",
      "tab\there\nnew line\r\f\b",
      std::string("nul\0byte", 8),
      "\x01\x1f\x7f",
      "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80",
      "bad \xff utf-8 \xc3",
      "\xed\xa0\x80 surrogate",
  };
  for (const std::string& text : texts) {
    EXPECT_EQ(rendered(text), nlohmann_dump(json(text))) << text;
    EXPECT_EQ(rendered(std::string_view(text)), nlohmann_dump(json(text))) << text;
  }
  EXPECT_EQ(rendered("plain"), "\"plain\"");
}

TEST(EventFieldsTest, ObjectsAreWrittenWithSortedKeysLikeAnNlohmannObject) {
  const Field inner[] = {{"sequencer", 2U}, {"coordinator", 1U}};
  const Field fields[] = {{"text", "c4Bid375"},
                          {"blocked", std::span<const Field>(inner)},
                          {"task", nullptr},
                          {"utility", 80.0},
                          {"decoded", true},
                          {"Zeta", -1},
                          {"empty", std::span<const Field>()}};
  std::string out;
  append_json_object(out, fields);
  const json expected = {{"text", "c4Bid375"},
                         {"blocked", {{"sequencer", 2}, {"coordinator", 1}}},
                         {"task", nullptr},
                         {"utility", 80.0},
                         {"decoded", true},
                         {"Zeta", -1},
                         {"empty", json::object()}};
  EXPECT_EQ(out, nlohmann_dump(expected));
  EXPECT_EQ(out,
            R"({"Zeta":-1,"blocked":{"coordinator":1,"sequencer":2},"decoded":true,)"
            R"("empty":{},"task":null,"text":"c4Bid375","utility":80.0})");
}

TEST(EventFieldsTest, OfARepeatedKeyTheFirstGivenWins) {
  const Field stamps[] = {{"event", "say"}, {"cycle", 12}};
  const Field fields[] = {{"cycle", 99}, {"event", "fake"}, {"kind", "bid"}};
  std::string out;
  append_json_object(out, stamps, fields);
  EXPECT_EQ(out, R"({"cycle":12,"event":"say","kind":"bid"})");
}

TEST(EventFieldsTest, ManyFieldsAreStillSorted) {
  std::vector<std::string> keys;
  json expected = json::object();
  for (int i = 0; i < 40; ++i) {
    keys.push_back(fmt::format("k{}", (i * 7) % 40));
    expected[keys.back()] = i;
  }
  std::vector<Field> fields;
  for (int i = 0; i < 40; ++i) {
    fields.push_back({keys[static_cast<std::size_t>(i)], i});
  }
  std::string out;
  append_json_object(out, fields);
  EXPECT_EQ(out, nlohmann_dump(expected));
}

}  // namespace
}  // namespace hamr::agent::telemetry
