#include "cli/render/experiment_views.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "cli/render/table.hpp"
#include "cli/render/text.hpp"
#include "cli/render/thesis_chapter5.hpp"

namespace hamr::cli::render {
namespace {

const nlohmann::json kAbsent;

const nlohmann::json& member(const nlohmann::json& object, const char* key) {
  if (!object.is_object()) {
    return kAbsent;
  }
  const auto it = object.find(key);
  return it == object.end() ? kAbsent : *it;
}

long count_of(const nlohmann::json& progress, const char* key) {
  const auto& value = member(progress, key);
  return value.is_number_integer() ? value.get<long>() : 0;
}

// A statistic with `digits` decimals; "-" when the report left it null.
std::string decimal(const nlohmann::json& value, int digits = 2) {
  if (!value.is_number()) {
    return "-";
  }
  return fmt::format("{:.{}f}", value.get<double>(), digits);
}

std::string decimal(double value, int digits = 2) { return fmt::format("{:.{}f}", value, digits); }

std::string interval(const nlohmann::json& range) {
  if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number()) {
    return "-";
  }
  return fmt::format("[{}, {}]", decimal(range[0]), decimal(range[1]));
}

// A p-value: "<0.0001" below that, else three significant digits.
std::string p_value(const nlohmann::json& p) {
  if (!p.is_number()) {
    return "-";
  }
  const double value = p.get<double>();
  return value < 0.0001 ? "<0.0001" : fmt::format("{:.3g}", value);
}

std::string yes_no(const nlohmann::json& value, const char* yes, const char* no) {
  return value.is_boolean() ? (value.get<bool>() ? yes : no) : "-";
}

// The report's `by_kills` (robustness plans) as a table with its legend;
// empty when no arm kills.
std::string kills_table(const nlohmann::json& rows) {
  if (!rows.is_array() || rows.empty()) {
    return "";
  }
  Table table({"ARCH", "K", "ARMS", "N", "MEAN", "TASKS DONE", "RE-AWARD", "NOT RE-AWARDED",
               "SENT", "HEARD", "BLOCKED"});
  for (const std::size_t column : {1U, 3U, 4U, 5U, 6U, 7U, 8U, 9U, 10U}) {
    table.align_right(column);
  }
  for (const auto& row : rows) {
    std::string arms;
    for (const auto& arm : member(row, "arms")) {
      arms += (arms.empty() ? "" : ",") + (arm.is_string() ? arm.get<std::string>() : "-");
    }
    const auto& messages = member(row, "studied_messages_per_game");
    table.add_row({field(row, "architecture"), field(row, "k"), arms.empty() ? "-" : arms,
                   field(row, "n"), decimal(member(row, "mean_goal_diff")),
                   decimal(member(row, "task_completion")),
                   decimal(member(row, "median_reaward_cycles"), 1),
                   field(row, "kills_not_reawarded"), decimal(member(messages, "sent"), 0),
                   decimal(member(messages, "heard"), 0), decimal(member(messages, "blocked"), 0)});
  }
  return "\n" + table.render() +
         "K: robots of the studied team killed (arms pooled per architecture and k); MEAN: goal "
         "differential; TASKS DONE: share of the injected tasks completed; RE-AWARD: median "
         "cycles from a holder's death to the re-award; SENT, HEARD, BLOCKED: the studied team's "
         "messages a game.\n";
}

std::string arm_count(const nlohmann::json& experiment) {
  const auto& arms = member(member(experiment, "plan"), "arms");
  const std::size_t n = arms.is_array() ? arms.size() : 0;
  return fmt::format("{} arm{}", n, n == 1 ? "" : "s");
}

}  // namespace

std::string progress_counts(const nlohmann::json& progress) {
  std::string out = fmt::format("{} of {} games done, {} running, {} pending",
                                count_of(progress, "finished"), count_of(progress, "games"),
                                count_of(progress, "running"), count_of(progress, "pending"));
  if (const long failed = count_of(progress, "failed"); failed > 0) {
    out += fmt::format(", {} failed", failed);
  }
  if (const long stopped = count_of(progress, "stopped"); stopped > 0) {
    out += fmt::format(", {} stopped", stopped);
  }
  return out;
}

std::string progress_line(const nlohmann::json& progress, std::optional<long> eta_seconds,
                          int width) {
  const long games = count_of(progress, "games");
  const long over = count_of(progress, "finished") + count_of(progress, "failed") +
                    count_of(progress, "stopped");
  const int filled =
      games > 0 ? static_cast<int>(std::clamp(over * width / games, 0L, static_cast<long>(width)))
                : 0;
  return fmt::format("[{}{}] {}, ETA {}", std::string(filled, '#'),
                     std::string(width - filled, '.'), progress_counts(progress),
                     eta_seconds ? duration(*eta_seconds) : "-");
}

std::string experiment_created(const nlohmann::json& experiment) {
  std::string text = fmt::format(
      "experiment {} {} {}: {} games in {}, {} at a time, seed {}\n", field(experiment, "id"),
      field(experiment, "name"), field(experiment, "status"),
      count_of(member(experiment, "progress"), "games"), arm_count(experiment),
      field(experiment, "parallel"), field(experiment, "seed"));
  const auto& warnings = member(experiment, "warnings");
  if (warnings.is_array()) {
    for (const auto& warning : warnings) {
      if (warning.is_string()) {
        text += fmt::format("warning: {}\n", warning.get<std::string>());
      }
    }
  }
  return text;
}

std::string experiment_imported(const nlohmann::json& result) {
  std::string text;
  const auto& bundles = member(result, "bundles");
  if (bundles.is_array()) {
    for (const auto& bundle : bundles) {
      text += fmt::format("shard {} of {}: {} games imported, {} already there, {} not played ({})\n",
                          field(bundle, "shard"), field(bundle, "of"), field(bundle, "imported"),
                          field(bundle, "already"), field(bundle, "unplayed"),
                          field(bundle, "path"));
    }
  }
  const auto& experiment = member(result, "experiment");
  const bool created = result.contains("created") && result["created"].is_boolean() &&
                       result["created"].get<bool>();
  text += fmt::format("experiment {} {} {}{}: {}\n", field(experiment, "id"),
                      field(experiment, "name"), field(experiment, "status"),
                      created ? " (new)" : "", progress_counts(member(experiment, "progress")));
  return text;
}

std::string experiment_stopping(const nlohmann::json& experiment) {
  return fmt::format("experiment {}: {} ({})\n", field(experiment, "id"),
                     field(experiment, "status"), progress_counts(member(experiment, "progress")));
}

std::string experiment_plans(const nlohmann::json& plans) {
  const auto& items = member(plans, "plans");
  if (!items.is_array() || items.empty()) {
    return "no plans\n";
  }
  Table table({"NAME", "STUDIED", "ARMS", "GAMES", "ARM NAMES"});
  table.align_right(2);
  table.align_right(3);
  for (const auto& plan : items) {
    const auto& arms = member(plan, "arms");
    long games = 0;
    std::string names;
    if (arms.is_array()) {
      for (const auto& arm : arms) {
        const auto& count = member(arm, "games");
        games += count.is_number_integer() ? count.get<long>() : 0;
        names += (names.empty() ? "" : ", ") + field(arm, "name");
      }
    }
    table.add_row({field(plan, "name"), field(plan, "studied"),
                   std::to_string(arms.is_array() ? arms.size() : 0), std::to_string(games),
                   names.empty() ? "-" : names});
  }
  return table.render();
}

std::string experiment_list(const nlohmann::json& list) {
  const auto& items = member(list, "items");
  if (!items.is_array() || items.empty()) {
    const auto offset = list.value("offset", 0L);
    if (offset > 0) {
      return fmt::format("no experiments at offset {} (total {})\n", offset,
                         list.value("total", 0L));
    }
    return "no experiments\n";
  }
  Table table({"ID", "NAME", "STATUS", "DONE", "RUNNING", "STUDIED", "CREATED"});
  table.align_right(0);
  table.align_right(3);
  table.align_right(4);
  for (const auto& experiment : items) {
    const auto& progress = member(experiment, "progress");
    table.add_row({field(experiment, "id"), field(experiment, "name"),
                   field(experiment, "status"),
                   fmt::format("{}/{}", count_of(progress, "finished"), count_of(progress, "games")),
                   std::to_string(count_of(progress, "running")), field(experiment, "studied"),
                   timestamp(member(experiment, "created_at"))});
  }
  return table.render() + page_footer(list);
}

std::string experiment_details(const nlohmann::json& experiment) {
  std::string arms;
  for (const auto& arm : member(member(experiment, "plan"), "arms")) {
    arms += fmt::format("{}{} ({} games)", arms.empty() ? "" : ", ", field(arm, "name"),
                        field(arm, "games"));
  }
  std::vector<std::pair<std::string, std::string>> rows = {
      {"experiment", fmt::format("{}  {}  {}", field(experiment, "id"), field(experiment, "name"),
                                 field(experiment, "status"))},
      {"progress", progress_counts(member(experiment, "progress"))},
      {"studied", field(experiment, "studied")},
      {"arms", arms.empty() ? "-" : arms},
      {"seed", field(experiment, "seed")},
      {"sides", field(experiment, "sides")},
      {"parallel", field(experiment, "parallel")},
      {"created", timestamp(member(experiment, "created_at"))},
      {"ended", timestamp(member(experiment, "ended_at"))},
  };
  if (const auto& error = member(experiment, "error"); !error.is_null()) {
    rows.emplace_back("error", cell(error));
  }
  std::string out = key_values(rows);
  const auto& games = member(experiment, "games");
  if (!games.is_array() || games.empty()) {
    return out;
  }
  Table table({"ARM", "GAME", "SEED", "SIDE", "STATE", "MATCH", "SCORE", "DIFF", "CYCLES"});
  for (const std::size_t column : {1U, 2U, 5U, 7U, 8U}) {
    table.align_right(column);
  }
  for (const auto& game : games) {
    const bool scored = member(game, "studied_score").is_number();
    table.add_row({field(game, "arm_name"), field(game, "game"), field(game, "seed"),
                   field(game, "studied_side"), field(game, "state"), field(game, "match"),
                   scored ? fmt::format("{}:{}", field(game, "studied_score"),
                                        field(game, "opponent_score"))
                          : "-",
                   field(game, "goal_diff"), field(game, "cycles")});
  }
  out += '\n';
  return out + table.render();
}

std::string experiment_report(const nlohmann::json& report) {
  const auto& experiment = member(report, "experiment");
  const std::string studied = experiment.value("studied", "");
  const auto& plan_arms = member(member(experiment, "plan"), "arms");
  std::string out = fmt::format(
      "experiment {} {} {} ({}): goal differential of {}\n\n", field(experiment, "id"),
      field(experiment, "name"), field(experiment, "status"),
      progress_counts(member(experiment, "progress")), studied.empty() ? "-" : studied);

  // Each arm's thesis configuration, by arm name, for the comparisons.
  std::map<std::string, std::string> thesis_label;
  Table arms({"ARM", "N", "MEAN", "SD", "SE", "95% T CI", "BOOTSTRAP", "CHI2", "NORMAL", "SW P",
              "THESIS", "T.MEAN", "T.SD", "T.CHI2"});
  for (const std::size_t column : {1U, 2U, 3U, 4U, 7U, 9U, 11U, 12U, 13U}) {
    arms.align_right(column);
  }
  bool any_thesis = false;
  for (const auto& arm : member(report, "arms")) {
    const auto index = arm.value("arm", -1);
    std::optional<ThesisArm> thesis;
    if (plan_arms.is_array() && index >= 0 && static_cast<std::size_t>(index) < plan_arms.size()) {
      thesis = thesis_arm_for(plan_arms[index], studied);
    }
    const auto& chi2 = member(arm, "chi2");
    const std::string name = arm.value("name", arm.value("label", ""));
    if (thesis) {
      thesis_label[name] = thesis->label;
      any_thesis = true;
    }
    arms.add_row({name, field(arm, "n"), decimal(member(arm, "mean")), decimal(member(arm, "sd")),
                  decimal(member(arm, "se"), 3), interval(member(arm, "ci95")),
                  interval(member(arm, "bootstrap")), decimal(member(chi2, "statistic"), 3),
                  yes_no(member(chi2, "reject"), "rejected", "yes"),
                  p_value(member(member(arm, "shapiro_wilk"), "p")), thesis ? thesis->label : "-",
                  thesis ? decimal(thesis->mean) : "-", thesis ? decimal(thesis->sd) : "-",
                  thesis ? fmt::format("{:.4g}", thesis->chi2) : "-"});
  }
  out += arms.render();
  out += any_thesis ? "T.: the thesis' Table 5.2 (mean, sd of 30 games), Table 5.4 (chi2), "
                      "section 5.2.3 (Trilearn base team).\n"
                    : "T.: no arm reproduces a configuration of the thesis' Table 5.2.\n";
  out += "NORMAL: the chi2 of eq. 5.1 does not reject normality (threshold 5).\n";
  out += kills_table(member(report, "by_kills"));

  const auto& comparisons = member(report, "comparisons");
  if (!comparisons.is_array() || comparisons.empty()) {
    return out;
  }
  Table table({"FIRST", "SECOND", "Z", "SIG", "T.Z", "WELCH T", "P", "P HOLM", "MW U", "P",
               "P HOLM", "COHEN D"});
  for (const std::size_t column : {2U, 4U, 5U, 6U, 7U, 8U, 9U, 10U, 11U}) {
    table.align_right(column);
  }
  for (const auto& comparison : comparisons) {
    const std::string first = comparison.value("first", "");
    const std::string second = comparison.value("second", "");
    std::optional<double> thesis;
    if (thesis_label.contains(first) && thesis_label.contains(second)) {
      thesis = thesis_z(thesis_label[first], thesis_label[second]);
    }
    const auto& z = member(comparison, "z");
    const auto& welch = member(comparison, "welch");
    const auto& mann_whitney = member(comparison, "mann_whitney");
    table.add_row({first, second, decimal(member(z, "z")), yes_no(member(z, "significant"), "yes", "no"),
                   thesis ? decimal(*thesis) : "-", decimal(member(welch, "t")),
                   p_value(member(welch, "p")), p_value(member(welch, "p_holm")),
                   decimal(member(mann_whitney, "u"), 1),
                   // The p Holm adjusted: the exact one where there is one.
                   p_value(member(mann_whitney, "p_exact").is_number()
                               ? member(mann_whitney, "p_exact")
                               : member(mann_whitney, "p")),
                   p_value(member(mann_whitney, "p_holm")), decimal(member(comparison, "cohens_d"))});
  }
  out += '\n';
  out += table.render();
  out += "Z: eq. 5.3, z = sqrt(n) (x - mu) / sigma with x the second arm's mean, mu and sigma "
         "the first's; T.Z: the thesis' Table 5.6.\n";
  return out;
}

}  // namespace hamr::cli::render
