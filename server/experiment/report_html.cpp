#include "server/experiment/report_html.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

namespace hamr::server::experiment {

namespace {

using nlohmann::json;

constexpr const char* kStyle = R"(body{font-family:sans-serif;margin:2em;color:#222}
table{border-collapse:collapse;margin:1em 0}
th,td{border:1px solid #bbb;padding:.25em .5em;text-align:right;vertical-align:top}
th{background:#eee}td.name{text-align:left}
.note{color:#555;font-size:.9em}
.histograms{display:flex;flex-wrap:wrap;gap:1.5em}
figure{margin:0}svg text{font-size:11px;font-family:sans-serif}
rect.bar{fill:#4a78b0}
)";

// A number of the report with `digits` decimals, or "—" when it is not one.
std::string number(const json& value, int digits = 3) {
  if (!value.is_number()) {
    return "—";
  }
  if (value.is_number_integer()) {
    return std::to_string(value.get<long long>());
  }
  return fmt::format("{:.{}f}", value.get<double>(), digits);
}

std::string interval(const json& value) {
  if (!value.is_array() || value.size() != 2) {
    return "—";
  }
  return fmt::format("[{}, {}]", number(value[0]), number(value[1]));
}

// "—" and the reason from the object's `errors` when `field` is null there.
std::string cell(const json& object, const char* field, const std::string& text) {
  if (!object.contains(field) || !object[field].is_null()) {
    return html_escape(text);
  }
  const json& errors = object.value("errors", json::object());
  if (errors.contains(field)) {
    return "— <span class=\"note\">" + html_escape(errors[field].value("message", "")) +
           "</span>";
  }
  return "—";
}

const json& member(const json& object, const char* field) {
  static const json null;
  return object.is_object() && object.contains(field) ? object[field] : null;
}

std::string yes_no(const json& value) {
  return value.is_boolean() ? (value.get<bool>() ? "yes" : "no") : "—";
}

std::string chi2_bins(const json& chi2) {
  std::string out;
  for (const auto& bin : member(chi2, "bins")) {
    const json& lo = member(bin, "lo");
    const json& hi = member(bin, "hi");
    out += fmt::format("{}({}, {}]: {} / {}", out.empty() ? "" : "<br>",
                       lo.is_number() ? number(lo, 2) : "−∞", hi.is_number() ? number(hi, 2) : "∞",
                       number(member(bin, "observed")), number(member(bin, "expected"), 2));
  }
  return out;
}

std::string arms_table(const json& arms) {
  std::string out =
      "<table class=\"arms\"><tr><th>arm</th><th>n</th><th>mean</th><th>sd</th><th>se</th>"
      "<th>95% t CI</th><th>bootstrap CI</th><th>χ² (eq. 5.1)</th><th>df</th><th>p</th>"
      "<th>rejects (χ² &gt; 5)</th><th>χ² bins: observed / expected</th>"
      "<th>Shapiro–Wilk W</th><th>p</th></tr>\n";
  for (const auto& arm : arms) {
    const json& chi2 = member(arm, "chi2");
    const json& sw = member(arm, "shapiro_wilk");
    out += fmt::format(
        "<tr><td class=\"name\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"name\">{}</td>"
        "<td>{}</td><td>{}</td></tr>\n",
        html_escape(arm.value("name", arm.value("label", ""))), number(member(arm, "n")),
        cell(arm, "mean", number(member(arm, "mean"))), cell(arm, "sd", number(member(arm, "sd"))),
        cell(arm, "se", number(member(arm, "se"))), cell(arm, "ci95", interval(member(arm, "ci95"))),
        cell(arm, "bootstrap", interval(member(arm, "bootstrap"))),
        cell(arm, "chi2", number(member(chi2, "statistic"))), number(member(chi2, "df")),
        number(member(chi2, "p")), yes_no(member(chi2, "reject")), chi2_bins(chi2),
        cell(arm, "shapiro_wilk", number(member(sw, "w"))), number(member(sw, "p")));
  }
  return out + "</table>\n";
}

std::string comparisons_table(const json& comparisons) {
  if (comparisons.empty()) {
    return "<p class=\"note\">One arm: nothing to compare.</p>\n";
  }
  std::string out =
      "<table class=\"comparisons\"><tr><th>first</th><th>second</th>"
      "<th>z (eq. 5.3): x</th><th>μ</th><th>σ</th><th>n</th><th>z</th><th>p</th>"
      "<th>significant</th><th>Welch t</th><th>df</th><th>p</th><th>p (Holm)</th>"
      "<th>Mann–Whitney U</th><th>p (exact without ties)</th><th>p (Holm)</th>"
      "<th>Cohen's d</th></tr>\n";
  for (const auto& c : comparisons) {
    const json& z = member(c, "z");
    const json& welch = member(c, "welch");
    const json& u = member(c, "mann_whitney");
    out += fmt::format(
        "<tr><td class=\"name\">{}</td><td class=\"name\">{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        html_escape(c.value("first", "")), html_escape(c.value("second", "")),
        cell(c, "z", number(member(z, "x"))), number(member(z, "mu")), number(member(z, "sigma")),
        number(member(z, "n")), number(member(z, "z")), number(member(z, "p"), 4),
        yes_no(member(z, "significant")), cell(c, "welch", number(member(welch, "t"))),
        number(member(welch, "df"), 2), number(member(welch, "p"), 4),
        number(member(welch, "p_holm"), 4), cell(c, "mann_whitney", number(member(u, "u"))),
        number(member(u, "p_exact").is_number() ? member(u, "p_exact") : member(u, "p"), 4),
        number(member(u, "p_holm"), 4),
        cell(c, "cohens_d", number(member(c, "cohens_d"))));
  }
  return out + "</table>\n";
}

// The report's `by_kills`: per studied architecture and k killed robots,
// the pooled games' goal differential, task completion and re-award delay.
std::string kills_table(const json& rows) {
  std::string out =
      "<table class=\"kills\"><tr><th>architecture</th><th>k killed</th><th>arms</th>"
      "<th>n</th><th>mean goal differential</th><th>task completion</th>"
      "<th>median re-award delay (cycles)</th><th>kills not re-awarded</th>"
      "<th>studied messages a game: sent / heard / blocked</th></tr>\n";
  for (const auto& row : rows) {
    const json& messages = member(row, "studied_messages_per_game");
    std::string arms;
    for (const auto& arm : member(row, "arms")) {
      arms += (arms.empty() ? "" : ", ") + html_escape(arm.is_string() ? arm.get<std::string>() : "");
    }
    out += fmt::format(
        "<tr><td class=\"name\">{}</td><td>{}</td><td class=\"name\">{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{} / {} / {}</td></tr>\n",
        html_escape(row.value("architecture", "")), number(member(row, "k")), arms,
        number(member(row, "n")), number(member(row, "mean_goal_diff")),
        number(member(row, "task_completion")), number(member(row, "median_reaward_cycles"), 1),
        number(member(row, "kills_not_reawarded")), number(member(messages, "sent"), 0),
        number(member(messages, "heard"), 0), number(member(messages, "blocked"), 0));
  }
  return out + "</table>\n";
}

// The whole goal differentials of `arm` (a non-integer is rounded to its bin).
std::map<long long, int> tally(const json& arm) {
  std::map<long long, int> counts;
  for (const auto& value : member(arm, "goal_diffs")) {
    if (value.is_number()) {
      ++counts[std::llround(value.get<double>())];
    }
  }
  return counts;
}

// One arm's histogram: a bar per goal differential of [low, high], the
// y axis up to `peak` games.
std::string histogram(const json& arm, long long low, long long high, int peak) {
  constexpr int kBarWidth = 18, kPlotHeight = 140, kLeft = 30, kTop = 10, kBottom = 30;
  const auto counts = tally(arm);
  const long long bins = high - low + 1;
  const int width = kLeft + static_cast<int>(bins) * kBarWidth + 10;
  const int height = kTop + kPlotHeight + kBottom;
  const std::string name = html_escape(arm.value("name", arm.value("label", "")));
  std::string out = fmt::format(
      "<figure><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" role=\"img\" aria-label=\"goal differential of {2}\">\n",
      width, height, name);
  out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#222\"/>\n", kLeft,
                     kTop + kPlotHeight, width - 10);
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", kLeft - 4,
                     kTop + 10, peak);
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">0</text>\n", kLeft - 4,
                     kTop + kPlotHeight);
  for (long long value = low; value <= high; ++value) {
    const int x = kLeft + static_cast<int>(value - low) * kBarWidth;
    const auto found = counts.find(value);
    const int count = found == counts.end() ? 0 : found->second;
    if (count > 0) {
      const int bar = peak > 0 ? count * kPlotHeight / peak : 0;
      out += fmt::format(
          "<rect class=\"bar\" data-goal-diff=\"{}\" data-count=\"{}\" x=\"{}\" y=\"{}\" "
          "width=\"{}\" height=\"{}\"><title>{} games at {}</title></rect>\n",
          value, count, x + 1, kTop + kPlotHeight - bar, kBarWidth - 2, bar, count, value);
    }
    out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                       x + kBarWidth / 2, kTop + kPlotHeight + 14, value);
  }
  out += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">goal differential</text>\n</svg>"
      "<figcaption>{} (n = {})</figcaption></figure>\n",
      kLeft + static_cast<int>(bins) * kBarWidth / 2, height - 2, name, number(member(arm, "n")));
  return out;
}

// Every arm's histogram on one axis: the goal differentials of all arms (0
// when there is none) and the tallest bar of any.
std::string histograms(const json& arms) {
  long long low = 0, high = 0;
  int peak = 1;
  for (const auto& arm : arms) {
    for (const auto& [value, count] : tally(arm)) {
      low = std::min(low, value);
      high = std::max(high, value);
      peak = std::max(peak, count);
    }
  }
  std::string out = "<div class=\"histograms\">\n";
  for (const auto& arm : arms) {
    out += histogram(arm, low, high, peak);
  }
  return out + "</div>\n";
}

}  // namespace

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string report_html(const json& report) {
  const json& experiment = member(report, "experiment");
  const json& plan = member(experiment, "plan");
  const std::string name =
      experiment.is_object() ? experiment.value("name", plan.is_object() ? plan.value("name", "") : "")
                             : "";
  const json& arms = member(report, "arms").is_array() ? report["arms"] : json::array();
  const json& comparisons =
      member(report, "comparisons").is_array() ? report["comparisons"] : json::array();
  std::string out = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<title>Experiment {0} — {1}</title><style>{2}</style></head><body>\n"
      "<h1>Experiment {0}: {1}</h1>\n<p>Status {3}; studied team {4}; seed {5}. "
      "Statistic: the studied team's goal differential per finished game.</p>\n",
      number(member(experiment, "id")), html_escape(name),
      kStyle, html_escape(experiment.is_object() ? experiment.value("status", "") : ""),
      html_escape(plan.is_object() ? plan.value("studied", "") : ""),
      number(member(experiment, "seed")));
  out += "<h2>Goal differential per arm</h2>\n" + histograms(arms);
  out += "<h2>Arms</h2>\n" + arms_table(arms);
  out +=
      "<h2>Between arms</h2>\n<p class=\"note\">Every signed statistic is of second minus "
      "first; the z-test of equation 5.3 takes the first arm for the population (μ, σ) and the "
      "second's mean for x, as Table 5.6 does.</p>\n" +
      comparisons_table(comparisons);
  const json& by_kills = member(report, "by_kills");
  if (by_kills.is_array() && !by_kills.empty()) {
    out +=
        "<h2>Robustness: per k robots killed</h2>\n<p class=\"note\">The arms that kill k "
        "robots of the studied team, pooled per architecture and k; the re-award delay runs "
        "from a task holder's death to the task's re-award.</p>\n" +
        kills_table(by_kills);
  }
  return out + "</body></html>\n";
}

}  // namespace hamr::server::experiment
