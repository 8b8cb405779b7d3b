#include "server/experiment/report_html.hpp"

#include <cstddef>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace hamr::server::experiment {
namespace {

using nlohmann::json;

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
    ++count;
  }
  return count;
}

// The text of the k-th <svg>…</svg> of `html`.
std::string svg(const std::string& html, std::size_t k) {
  std::size_t at = 0;
  for (std::size_t i = 0; i <= k; ++i) {
    at = html.find("<svg", i == 0 ? 0 : at + 1);
  }
  return html.substr(at, html.find("</svg>", at) - at);
}

// The data-count of every bar of one histogram, summed.
int bar_total(const std::string& histogram) {
  static const std::regex bar(R"re(<rect class="bar" data-goal-diff="-?\d+" data-count="(\d+)")re");
  int total = 0;
  for (std::sregex_iterator it(histogram.begin(), histogram.end(), bar), end; it != end; ++it) {
    total += std::stoi((*it)[1]);
  }
  return total;
}

// A report as GET /report answers it, two arms, the first with a name that
// must be escaped and a statistic left undefined.
json two_arm_report() {
  return {
      {"experiment",
       {{"id", 4},
        {"status", "finished"},
        {"seed", 7},
        {"plan", {{"name", "mine <b>&</b>"}, {"studied", "HAMR \"A\""}}}}},
      {"statistic", "goal_diff"},
      {"arms",
       {{{"name", "<script>alert(1)</script>"},
         {"n", 5},
         {"goal_diffs", {2, -1, 0, 2, 3}},
         {"mean", 1.2},
         {"sd", 1.6431676725154984},
         {"se", 0.7348469228349535},
         {"ci95", {-0.84, 3.24}},
         {"bootstrap", {0.0, 2.4}},
         {"chi2",
          {{"statistic", 0.5},
           {"df", 1},
           {"p", 0.48},
           {"reject", false},
           {"bins", {{{"lo", nullptr}, {"hi", 1.2}, {"observed", 2}, {"expected", 2.5}},
                     {{"lo", 1.2}, {"hi", nullptr}, {"observed", 3}, {"expected", 2.5}}}}}},
         {"shapiro_wilk", nullptr},
         {"errors",
          {{"shapiro_wilk", {{"code", "too_few"}, {"message", "needs n >= 3 & <5000"}}}}}},
        {{"name", "lma"},
         {"n", 3},
         {"goal_diffs", {-3, -3, 0}},
         {"mean", -2.0},
         {"errors", json::object()}}}},
      {"comparisons",
       {{{"first", "<script>alert(1)</script>"},
         {"second", "lma"},
         {"z", {{"x", -2.0}, {"mu", 1.2}, {"sigma", 1.64}, {"n", 3}, {"z", -3.38}, {"p", 0.0007},
                {"significant", true}}},
         {"welch", {{"t", -2.9}, {"df", 5.6}, {"p", 0.03}, {"p_holm", 0.03}}},
         {"mann_whitney", {{"u", 1.5}, {"p", 0.1}, {"p_holm", 0.1}}},
         {"cohens_d", -1.9},
         {"errors", json::object()}}}}};
}

TEST(ReportHtmlTest, DrawsOneHistogramPerArmWhoseBarsSumToItsGames) {
  const std::string html = report_html(two_arm_report());
  ASSERT_EQ(count_of(html, "<svg"), 2u) << html;
  EXPECT_EQ(bar_total(svg(html, 0)), 5);
  EXPECT_EQ(bar_total(svg(html, 1)), 3);
  // The first arm's 2 twice is one bar of two games; the axes are common.
  EXPECT_NE(svg(html, 0).find(R"(data-goal-diff="2" data-count="2")"), std::string::npos);
  EXPECT_NE(svg(html, 1).find(R"(data-goal-diff="-3" data-count="2")"), std::string::npos);
  EXPECT_NE(svg(html, 1).find(">3</text>"), std::string::npos);
}

TEST(ReportHtmlTest, EscapesEveryTextOfThePlan) {
  const std::string html = report_html(two_arm_report());
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("mine &lt;b&gt;&amp;&lt;/b&gt;"), std::string::npos);
  EXPECT_NE(html.find("HAMR &quot;A&quot;"), std::string::npos);
  EXPECT_NE(html.find("needs n &gt;= 3 &amp; &lt;5000"), std::string::npos);
  EXPECT_EQ(html_escape("a'b"), "a&#39;b");
}

TEST(ReportHtmlTest, IsSelfContainedWithTheStatisticsTables) {
  const std::string html = report_html(two_arm_report());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<style>"), std::string::npos);
  for (const char* external : {"<script", "<link", "src=", "href=", "@import", "url("}) {
    EXPECT_EQ(html.find(external), std::string::npos) << external;
  }
  EXPECT_NE(html.find("<table class=\"arms\">"), std::string::npos);
  EXPECT_NE(html.find("<table class=\"comparisons\">"), std::string::npos);
  EXPECT_NE(html.find("<td>1.200</td><td>1.643</td><td>0.735</td><td>[-0.840, 3.240]</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("(−∞, 1.20]: 2 / 2.50"), std::string::npos);
  EXPECT_NE(html.find("<td>-3.380</td><td>0.0007</td><td>yes</td>"), std::string::npos);
}

// Holm adjusts Mann-Whitney's exact p where there is one (no ties): the
// page shows that p beside it, else the normal approximation's.
TEST(ReportHtmlTest, ShowsTheMannWhitneyPThatHolmAdjusted) {
  json report = two_arm_report();
  EXPECT_NE(report_html(report).find("<td>1.500</td><td>0.1000</td><td>0.1000</td>"),
            std::string::npos)
      << report_html(report);
  report["comparisons"][0]["mann_whitney"] = {
      {"u", 1.5}, {"p", 0.1}, {"p_exact", 0.0625}, {"p_holm", 0.0625}};
  const std::string html = report_html(report);
  EXPECT_NE(html.find("<td>1.500</td><td>0.0625</td><td>0.0625</td>"), std::string::npos) << html;
}

TEST(ReportHtmlTest, AnExperimentWithoutFinishedGamesHasEmptyHistograms) {
  json report = two_arm_report();
  for (auto& arm : report["arms"]) {
    arm["goal_diffs"] = json::array();
    arm["n"] = 0;
  }
  const std::string html = report_html(report);
  EXPECT_EQ(count_of(html, "<svg"), 2u);
  EXPECT_EQ(bar_total(html), 0);
}

}  // namespace
}  // namespace hamr::server::experiment
