#include "server/store/csv.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace hamr::server::store {
namespace {

TEST(CsvTest, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv_field(""), "");
}

TEST(CsvTest, RendersRowsInColumnOrder) {
  const auto items = nlohmann::json::parse(R"([
    {"cycle":1,"robot":"left-4","data":{"a":1},"ok":true,"missing_is_empty":1},
    {"robot":null,"cycle":2,"data":[1,2],"ok":false}])");
  EXPECT_EQ(to_csv({"cycle", "robot", "data", "ok", "absent"}, items),
            "cycle,robot,data,ok,absent\r\n"
            "1,left-4,\"{\"\"a\"\":1}\",true,\r\n"
            "2,,\"[1,2]\",false,\r\n");
  EXPECT_EQ(to_csv({"x"}, nlohmann::json::array()), "x\r\n");
}

}  // namespace
}  // namespace hamr::server::store
