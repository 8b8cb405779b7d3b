#include "agent/robot/robot.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <utility>

#include "agent/telemetry/control_message.hpp"

namespace hamr::agent::robot {
namespace {

namespace coord = coordinator;
using nlohmann::json;

json assignees_json(const std::vector<int>& assignees) { return json(assignees); }

}  // namespace

Robot::Robot(RobotConfig config, std::unique_ptr<DecisionLayers> layers,
             telemetry::Telemetry& telemetry)
    : config_(std::move(config)),
      layers_(std::move(layers)),
      telemetry_(telemetry),
      world_(config_.team, config_.goalie) {
  if (config_.reconnect_unum > 0) {
    world_.set_unum(config_.reconnect_unum);
  }
}

void Robot::ensure_coordinator() {
  if (coordinator_ || !initialised_) {
    return;
  }
  coordinator_.emplace(world_.unum(), config_.goalie, config_.coordinator);
  for (const coord::Layer layer : coord::kAllLayers) {
    coordinator_->outbound().set_enabled(layer, config_.talking.contains(layer));
  }
  telemetry_.set_robot(world_.unum());
}

void Robot::absorb(const rcss::sensors::ServerMessage& message) {
  namespace sensors = rcss::sensors;
  world_.update(message);
  if (std::holds_alternative<sensors::PlayerInitReply>(message) ||
      std::holds_alternative<sensors::ReconnectReply>(message)) {
    initialised_ = true;
    ensure_coordinator();
    return;
  }
  const auto* hear = std::get_if<sensors::Hear>(&message);
  if (hear == nullptr || !coordinator_) {
    return;
  }
  const int now = world_.time();
  const auto fact = coordinator_->hear(*hear, now);
  if (!fact) {
    return;
  }
  // Kept by the world model only if newer than its own sighting.
  if (const auto* ball = std::get_if<coord::BallStatusMessage>(&*fact)) {
    world_.receive_ball(ball->cycle, ball->position, ball->velocity);
  } else if (const auto* attacker = std::get_if<coord::OpponentAttackerMessage>(&*fact)) {
    world_.receive_player(false, attacker->opponent, attacker->cycle, attacker->position);
  }
}

void Robot::control_error(std::string code, std::string message, int cycle) {
  spdlog::warn("control: {} ({})", message, code);
  telemetry_.emit("control_error", cycle, {{"code", std::move(code)}, {"message", std::move(message)}});
}

void Robot::control(std::string_view line) {
  const int cycle = world_.time();
  auto parsed = telemetry::parse_control(line);
  if (!parsed) {
    control_error(parsed.error().code, parsed.error().message, cycle);
    return;
  }
  std::visit(
      [&](const auto& message) {
        using T = std::decay_t<decltype(message)>;
        if constexpr (std::is_same_v<T, telemetry::Shutdown>) {
          shutdown_ = true;
        } else if constexpr (std::is_same_v<T, telemetry::SetGoal>) {
          layers_->set_goal(message);
        } else if constexpr (std::is_same_v<T, telemetry::SetComm>) {
          config_.talking.clear();
          for (const auto& name : message.layers) {
            if (const auto layer = coord::layer_from_string(name)) {
              config_.talking.insert(*layer);
            }
          }
          if (coordinator_) {
            for (const coord::Layer layer : coord::kAllLayers) {
              coordinator_->outbound().set_enabled(layer, config_.talking.contains(layer));
            }
          }
        } else if constexpr (std::is_same_v<T, telemetry::CancelTask>) {
          if (coordinator_) {
            coordinator_->cancel(message.id, cycle);
          }
        } else if constexpr (std::is_same_v<T, telemetry::InjectTask>) {
          if (!coordinator_) {
            control_error("control.not_ready", "no init reply yet: task refused", cycle);
            return;
          }
          const auto& task = message.task;
          if (task.kind == coord::TaskKind::Formation || task.kind == coord::TaskKind::Play) {
            // Team goals steer the Deliberator of every robot; nothing to bid.
            layers_->set_goal({task.kind == coord::TaskKind::Formation
                                   ? telemetry::SetGoal::Kind::Formation
                                   : telemetry::SetGoal::Kind::Play,
                               task.params.name});
          }
          if (auto added = coordinator_->inject(task, cycle); !added) {
            control_error("control.task_refused", std::string(coord::to_string(added.error())),
                          cycle);
          }
        }
      },
      *parsed);
}

bool Robot::time_over() const { return world_.play_mode() == rcss::PlayMode::TimeOver; }

void Robot::report(const coord::CoordinatorReport& report, int cycle) {
  for (const auto& utility : report.utilities) {
    telemetry_.emit("utility", cycle,
                    {{"what", utility.what},
                     {"target", utility.target},
                     {"utility", utility.utility},
                     {"wire", utility.wire}});
  }
  for (const auto& bid : report.bids) {
    telemetry_.emit("bid", cycle,
                    {{"task", bid.task}, {"unum", bid.unum}, {"utility", bid.utility}, {"own", bid.own}});
  }
  for (const auto& event : report.task_events) {
    json fields{{"task", event.task},
                {"from", event.from ? json(coord::to_string(*event.from)) : json(nullptr)},
                {"to", coord::to_string(event.to)},
                {"assignees", assignees_json(event.assignees)},
                {"reassigned", event.reassigned},
                {"reason", event.reason}};
    if (event.to == coord::TaskState::Awarded) {
      telemetry_.emit("award", cycle,
                      {{"task", event.task},
                       {"assignees", assignees_json(event.assignees)},
                       {"reassigned", event.reassigned},
                       {"self", std::find(event.assignees.begin(), event.assignees.end(),
                                          world_.unum()) != event.assignees.end()}});
    }
    telemetry_.emit("task_state", event.cycle, std::move(fields));
  }
  for (const auto& heard : report.heard) {
    telemetry_.emit("heard", cycle,
                    {{"from", heard.unum},
                     {"text", heard.text},
                     {"kind", heard.kind},
                     {"decoded", heard.decoded}});
  }
  for (const auto& alert : report.alerts) {
    layers_->alert(alert);
  }
}

CycleOutput Robot::decide() {
  const auto start = std::chrono::steady_clock::now();
  ensure_coordinator();
  const world::WorldState world = world_.state();
  const int cycle = world.cycle;
  CycleOutput output;
  if (!coordinator_) {
    return output;
  }
  coordinator_->gen_utility(world);
  report(coordinator_->take_report(), cycle);

  if (world_.self_type().id != layers_type_id_) {
    layers_type_id_ = world_.self_type().id;
    layers_->set_player_type(world_.server_params(), world_.self_type());
  }
  std::vector<LayerEvent> events;
  controller::Action action = layers_->decide(world, *coordinator_, events);
  // Only the outbound queue talks: the Controller's say channel is not used.
  action.say.reset();
  const auto pick = coordinator_->gen_msg(world);
  if (pick.said) {
    action.say = rcss::commands::Say{pick.said->text};
  }
  for (const auto& command : action.commands()) {
    world_.on_command_sent(command);
  }
  output.commands = action.to_rcss();
  output.decision_time = std::chrono::steady_clock::now() - start;
  ++cycles_;

  for (auto& event : events) {
    telemetry_.emit(event.name, cycle, std::move(event.fields));
  }
  if (pick.said) {
    telemetry_.emit("say", cycle,
                    {{"text", pick.said->text},
                     {"layer", coord::to_string(pick.said->layer)},
                     {"kind", pick.said->kind}});
  }
  for (const auto& blocked : pick.blocked) {
    telemetry_.emit("blocked", cycle,
                    {{"text", blocked.text},
                     {"layer", coord::to_string(blocked.layer)},
                     {"kind", blocked.kind}});
  }
  const auto counts = telemetry_.counts();
  telemetry_.emit(
      "cycle_stats", cycle,
      {{"decision_us",
        std::chrono::duration_cast<std::chrono::microseconds>(output.decision_time).count()},
       {"situation", world::to_string(world.high_level.situation)},
       {"task", coordinator_->current_task() ? json(coordinator_->current_task()->id)
                                             : json(nullptr)},
       {"dropped", counts.dropped}});
  return output;
}

}  // namespace hamr::agent::robot
