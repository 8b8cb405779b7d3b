#include "cli/render/match_views.hpp"

#include <fmt/format.h>

#include "cli/render/table.hpp"
#include "cli/render/text.hpp"

namespace hamr::cli::render {
namespace {

const nlohmann::json kNull;

const nlohmann::json& at(const nlohmann::json& object, const char* key) {
  if (!object.is_object()) {
    return kNull;
  }
  const auto it = object.find(key);
  return it == object.end() ? kNull : *it;
}

std::string score(const nlohmann::json& match) {
  return fmt::format("{}:{}", field(at(match, "left"), "score"),
                     field(at(match, "right"), "score"));
}

std::string server_line(const nlohmann::json& config) {
  const auto& server = at(config, "server");
  std::string out = field(server, "kind");
  const auto& synch = at(server, "synch_mode");
  if (synch.is_boolean()) {
    out += synch.get<bool>() ? ", synchronous" : ", real time";
  }
  if (const auto& half = at(server, "half_time"); half.is_number()) {
    out += fmt::format(", half time {} s", cell(half));
  }
  if (const auto& seed = at(server, "seed"); !seed.is_null()) {
    out += fmt::format(", seed {}", cell(seed));
  }
  if (const auto& binary = at(server, "binary"); binary.is_string()) {
    out += fmt::format(", {}", binary.get<std::string>());
  }
  if (const auto& host = at(server, "host");
      host.is_string() && field(server, "kind") == "external") {
    out += fmt::format(", {}:{}", host.get<std::string>(), field(server, "port"));
  }
  return out;
}

// "3/0/5": the experiment, arm and game a match is the latest attempt of;
// "-" for a match of no experiment.
std::string experiment_cell(const nlohmann::json& link) {
  if (!link.is_object()) {
    return "-";
  }
  return fmt::format("{}/{}/{}", field(link, "id"), field(link, "arm"), field(link, "game"));
}

std::string ports_line(const nlohmann::json& ports) {
  if (!ports.is_object()) {
    return "-";
  }
  return fmt::format("player {}, trainer {}, coach {}", field(ports, "player"),
                     field(ports, "trainer"), field(ports, "coach"));
}

}  // namespace

std::string match_created(const nlohmann::json& match) {
  std::string out = fmt::format("match {} {}: {} vs {}", field(match, "id"),
                                field(match, "status"), team(at(match, "left")),
                                team(at(match, "right")));
  // Only a server that takes a seed has one in its config.
  if (const auto& seed = at(at(at(match, "config"), "server"), "seed"); !seed.is_null()) {
    out += fmt::format(", seed {}", cell(seed));
  }
  return out + "\n";
}

std::string match_progress(const nlohmann::json& match, int cycle, int total, int left_score,
                           int right_score, std::optional<long> eta_seconds) {
  const auto name = [&](const char* side) {
    const auto& value = at(at(match, side), "name");
    return value.is_string() ? value.get<std::string>() : std::string(side);
  };
  const std::string eta =
      eta_seconds ? fmt::format("{}:{:02}", *eta_seconds / 60, *eta_seconds % 60) : "-";
  const long seconds = cycle / 10;
  return fmt::format("cycle {}/{} ({}:{:02})  {} {} : {} {}  ETA {}", cycle, total, seconds / 60,
                     seconds % 60, name("left"), left_score, right_score, name("right"), eta);
}

std::string match_stopping(const nlohmann::json& match) {
  return fmt::format("match {}: stop requested (status {})\n", field(match, "id"),
                     field(match, "status"));
}

std::string match_list(const nlohmann::json& list) {
  const auto& items = at(list, "items");
  if (!items.is_array() || items.empty()) {
    const auto offset = list.value("offset", 0L);
    if (offset > 0) {
      return fmt::format("no matches at offset {} (total {})\n", offset, list.value("total", 0L));
    }
    return "no matches\n";
  }
  Table table({"ID", "STATUS", "LEFT", "SCORE", "RIGHT", "CYCLE", "EXP/ARM/GAME", "CREATED"});
  table.align_right(0);
  table.align_right(3);
  table.align_right(5);
  for (const auto& match : items) {
    table.add_row({field(match, "id"), field(match, "status"), team(at(match, "left")),
                   score(match), team(at(match, "right")), field(match, "cycle"),
                   experiment_cell(at(match, "experiment")), timestamp(at(match, "created_at"))});
  }
  return table.render() + page_footer(list);
}

std::string match_details(const nlohmann::json& match) {
  std::vector<std::pair<std::string, std::string>> rows = {
      {"match", fmt::format("{}  {}", field(match, "id"), field(match, "status"))},
      {"left",
       fmt::format("{}  score {}", team(at(match, "left")), field(at(match, "left"), "score"))},
      {"right",
       fmt::format("{}  score {}", team(at(match, "right")), field(at(match, "right"), "score"))},
      {"cycle", fmt::format("{}  {}", cycle_clock(at(match, "cycle")), field(match, "play_mode"))},
      {"server", server_line(at(match, "config"))},
      {"ports", ports_line(at(match, "ports"))},
  };
  if (const auto& link = at(match, "experiment"); link.is_object()) {
    rows.emplace_back("experiment", fmt::format("{}, arm {}, game {}", field(link, "id"),
                                                field(link, "arm"), field(link, "game")));
  }
  rows.insert(rows.end(), {
      {"created", timestamp(at(match, "created_at"))},
      {"started", timestamp(at(match, "started_at"))},
      {"ended", timestamp(at(match, "ended_at"))},
  });
  if (const auto ran = seconds_between(at(match, "started_at"), at(match, "ended_at"))) {
    rows.emplace_back("ran for", duration(*ran));
  }
  if (const auto& error = at(match, "error"); !error.is_null()) {
    rows.emplace_back("error", cell(error));
  }
  return key_values(rows);
}

std::string match_summary(const nlohmann::json& summary) {
  const auto& score_json = at(summary, "score");
  const auto& telemetry = at(summary, "telemetry");
  const auto& tasks = at(summary, "tasks");
  std::string out = key_values({
      {"match", fmt::format("{}  {}", field(summary, "match"), field(summary, "status"))},
      {"score",
       fmt::format("left {} : {} right", field(score_json, "left"), field(score_json, "right"))},
      {"cycles", cycle_clock(at(summary, "cycles"))},
      {"tasks",
       fmt::format("injected {}, completed {}, failed {}, expired {}, cancelled {}",
                   field(tasks, "injected"), field(tasks, "completed"), field(tasks, "failed"),
                   field(tasks, "expired"), field(tasks, "cancelled"))},
      {"telemetry", fmt::format("{} events stored, {} dropped", field(telemetry, "stored"),
                                field(telemetry, "dropped"))},
  });

  Table messages({"SIDE", "LAYER", "SENT", "HEARD", "BLOCKED"});
  for (std::size_t c = 2; c < 5; ++c) {
    messages.align_right(c);
  }
  for (const char* side : {"left", "right"}) {
    const auto& layers = at(at(summary, "messages"), side);
    if (!layers.is_object()) {
      continue;
    }
    for (const auto& [layer, counts] : layers.items()) {
      messages.add_row(
          {side, layer, field(counts, "sent"), field(counts, "heard"), field(counts, "blocked")});
    }
  }
  out += "\nmessages\n";
  out += messages.empty() ? "  none recorded\n" : messages.render();

  Table kills({"ROBOT", "CYCLE", "TASKS", "RE-AWARDED AFTER"});
  kills.align_right(1);
  const auto& kill_list = at(summary, "kills");
  if (kill_list.is_array()) {
    for (const auto& kill : kill_list) {
      const auto& after = at(kill, "reawarded_after_cycles");
      kills.add_row({field(kill, "robot"), field(kill, "cycle"), field(kill, "tasks"),
                     after.is_number() ? fmt::format("{} cycles ({:.1f} s)", cell(after),
                                                     after.get<double>() / 10.0)
                                       : std::string("not re-awarded")});
    }
  }
  out += "\nkills\n";
  out += kills.empty() ? "  no robot was killed\n" : kills.render();

  // The auction's agreement: sides whose robots awarded a task.
  Table agreement({"SIDE", "TASK-CYCLES", "DISAGREED", "SHARE", "MOST RE-AWARDS"});
  for (std::size_t c = 1; c < 5; ++c) {
    agreement.align_right(c);
  }
  for (const char* side : {"left", "right"}) {
    const auto& team = at(at(summary, "agreement"), side);
    const auto& share = at(team, "disagreement");
    if (!share.is_number()) {
      continue;
    }
    agreement.add_row({side, field(team, "task_cycles"), field(team, "disagreed_cycles"),
                       fmt::format("{:.1f} %", share.get<double>() * 100.0),
                       field(team, "max_reawards")});
  }
  out += "\nagreement\n";
  out += agreement.empty() ? "  no task was awarded\n" : agreement.render();
  return out;
}

std::string health(const nlohmann::json& health) {
  const auto running = health.value("matches_running", 0L);
  return fmt::format("manager {}, version {}, {} match{} running\n", field(health, "status"),
                     field(health, "version"), running, running == 1 ? "" : "es");
}

}  // namespace hamr::cli::render
