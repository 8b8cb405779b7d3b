#include "cli/render/thesis_chapter5.hpp"

#include <algorithm>
#include <array>
#include <tuple>

namespace hamr::cli::render {
namespace {

std::vector<std::string> sorted(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  return names;
}

const nlohmann::json* team_of(const nlohmann::json& arm, bool studied_side,
                              const std::string& studied) {
  for (const char* side : {"left", "right"}) {
    const auto it = arm.find(side);
    if (it == arm.end() || !it->is_object()) {
      continue;
    }
    if ((it->value("name", "") == studied) == studied_side) {
      return &*it;
    }
  }
  return nullptr;
}

// The thesis played full teams: a team of fewer robots plays another game.
bool full_team(const nlohmann::json& team) {
  const auto players = team.find("players");
  return players == team.end() || !players->is_number_integer() || players->get<int>() == 11;
}

// The thesis' games had no faults: an arm that injects a task or kills
// robots (the robustness plan's) plays another game.
bool has_faults(const nlohmann::json& arm) {
  const auto faults = arm.find("faults");
  return faults != arm.end() && faults->is_object() && !faults->empty();
}

}  // namespace

const std::vector<ThesisArm>& thesis_arms() {
  // Table 5.2 (mean, sd) and Table 5.4 (χ²; the Controller row with two
  // outliers removed, as the thesis says); section 5.2.3 for the base team.
  static const std::vector<ThesisArm> arms = {
      {"All Layers", sorted({"controller", "sequencer", "deliberator"}), 8.3, 2.94, 2.6096},
      {"Deliberator", {"deliberator"}, 8.1, 2.35, 0.5303},
      {"Sequencer", {"sequencer"}, 11.07, 2.5, 4.0096},
      {"Controller", {"controller"}, 3.37, 1.35, 1.4779},
      {"Cont & Seq", sorted({"controller", "sequencer"}), 11.1, 1.97, 1.3732},
      {"Cont & Del", sorted({"controller", "deliberator"}), 2.3, 1.12, 1.2617},
      {"Seq & Del", sorted({"sequencer", "deliberator"}), 11.4, 1.28, 0.00052854},
      {"Trilearn base", {}, 0.10, 0.9948, 5.1601},
  };
  return arms;
}

std::optional<ThesisArm> thesis_arm_for(const nlohmann::json& arm, const std::string& studied) {
  if (!arm.is_object() || has_faults(arm)) {
    return std::nullopt;
  }
  const auto* ours = team_of(arm, true, studied);
  const auto* theirs = team_of(arm, false, studied);
  if (ours == nullptr || theirs == nullptr || ours->value("architecture", "hamr") != "hamr" ||
      !full_team(*ours) || !full_team(*theirs)) {
    return std::nullopt;
  }
  const std::string architecture = theirs->value("architecture", "hamr");
  if (architecture == "reactive") {
    return thesis_arms().back();
  }
  if (architecture != "lma") {
    return std::nullopt;
  }
  const auto options = theirs->find("options");
  if (options == theirs->end() || !options->is_object() || !options->contains("comm_layers") ||
      !(*options)["comm_layers"].is_array()) {
    return std::nullopt;
  }
  std::vector<std::string> layers;
  for (const auto& layer : (*options)["comm_layers"]) {
    if (layer.is_string()) {
      layers.push_back(layer.get<std::string>());
    }
  }
  layers = sorted(std::move(layers));
  for (const auto& row : thesis_arms()) {
    if (!row.lma_comm.empty() && row.lma_comm == layers) {
      return row;
    }
  }
  return std::nullopt;
}

std::optional<double> thesis_z(const std::string& first, const std::string& second) {
  // Table 5.6: z = sqrt(30) (x - mu) / sigma, x the second configuration's
  // mean, mu and sigma the first's.
  using Row = std::tuple<const char*, const char*, double>;
  static constexpr std::array<Row, 21> kTable56 = {{
      {"All Layers", "Deliberator", -0.37},  {"All Layers", "Sequencer", 5.16},
      {"All Layers", "Controller", -9.18},   {"All Layers", "Cont & Seq", 5.22},
      {"All Layers", "Cont & Del", -11.18},  {"All Layers", "Seq & Del", 5.78},
      {"Deliberator", "Sequencer", 6.92},    {"Deliberator", "Controller", -9.37},
      {"Deliberator", "Cont & Seq", 6.98},   {"Deliberator", "Cont & Del", -13.50},
      {"Deliberator", "Seq & Del", 7.67},    {"Sequencer", "Controller", -16.87},
      {"Sequencer", "Cont & Seq", 0.0729},   {"Sequencer", "Cont & Del", -19.17},
      {"Sequencer", "Seq & Del", 0.7291},    {"Controller", "Cont & Seq", 31.34},
      {"Controller", "Cont & Del", -4.32},   {"Controller", "Seq & Del", 32.55},
      {"Cont & Seq", "Cont & Del", -24.45},  {"Cont & Seq", "Seq & Del", 0.8335},
      {"Cont & Del", "Seq & Del", 44.55},
  }};
  for (const auto& [a, b, z] : kTable56) {
    if (first == a && second == b) {
      return z;
    }
  }
  return std::nullopt;
}

}  // namespace hamr::cli::render
