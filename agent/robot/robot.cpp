#include "agent/robot/robot.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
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
    : Robot(std::move(config), std::move(layers), std::make_unique<coord::HamrSayArbiter>(),
            telemetry) {}

Robot::Robot(RobotConfig config, std::unique_ptr<DecisionLayers> layers,
             std::unique_ptr<coord::SayArbiter> arbiter, telemetry::Telemetry& telemetry)
    : config_(std::move(config)),
      layers_(std::move(layers)),
      telemetry_(telemetry),
      world_(config_.team, config_.goalie),
      arbiter_(std::move(arbiter)) {
  if (config_.reconnect_unum > 0) {
    world_.set_unum(config_.reconnect_unum);
  }
  apply_talking();
}

void Robot::apply_talking() {
  for (const coord::Layer layer : coord::kAllLayers) {
    outbound_.set_enabled(layer, config_.talking.contains(layer));
  }
}

void Robot::ensure_coordinator() {
  if (coordinator_ || solo_ || !initialised_) {
    return;
  }
  if (config_.coordinated) {
    coordinator_.emplace(world_.unum(), config_.goalie, config_.coordinator);
  } else {
    solo_.emplace(world_.unum(), config_.goalie, config_.coordinator);
  }
  telemetry_.set_robot(world_.unum());
}

nlohmann::json Robot::blocked_json() const {
  json out = json::object();
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < coord::kAllLayers.size(); ++i) {
    out[std::string(coord::to_string(coord::kAllLayers[i]))] = blocked_totals_[i];
    total += blocked_totals_[i];
  }
  out["total"] = total;
  return out;
}

void Robot::hear_alone(const rcss::sensors::Hear& hear) {
  if (hear.source != rcss::sensors::HearSource::Teammate || hear.partial || !hear.unum ||
      *hear.unum == world_.unum()) {
    return;
  }
  const int now = world_.time();
  auto decoded = coord::MessageCodec::decode(hear.message, now);
  if (!decoded) {
    telemetry_.emit_fields("heard", now,
                           {{"from", *hear.unum},
                            {"text", hear.message},
                            {"kind", coord::to_string(decoded.error())},
                            {"decoded", false}});
    return;
  }
  telemetry_.emit_fields("heard", now,
                         {{"from", *hear.unum},
                          {"text", hear.message},
                          {"kind", coord::MessageCodec::kind(*decoded)},
                          {"decoded", true}});
  // The same fusion as HAMR's: kept only if newer than our own sighting.
  if (const auto* ball = std::get_if<coord::BallStatusMessage>(&*decoded)) {
    world_.receive_ball(ball->cycle, ball->position, ball->velocity);
  } else if (const auto* attacker = std::get_if<coord::OpponentAttackerMessage>(&*decoded)) {
    world_.receive_player(false, attacker->opponent, attacker->cycle, attacker->position);
  } else if (std::holds_alternative<coord::PlayMessage>(*decoded) ||
             std::holds_alternative<coord::BehaviorSetMessage>(*decoded)) {
    heard_for_layers_.push_back(*decoded);
  }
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
  if (hear == nullptr) {
    return;
  }
  if (!config_.coordinated) {
    if (initialised_) {
      hear_alone(*hear);
    }
    return;
  }
  if (!coordinator_) {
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
          apply_talking();
        } else if constexpr (std::is_same_v<T, telemetry::CancelTask>) {
          if (coordinator_) {
            coordinator_->cancel(message.id, cycle);
          } else if (solo_) {
            solo_->cancel(message.id, cycle);
          }
        } else if constexpr (std::is_same_v<T, telemetry::InjectTask>) {
          if (!coordinator_ && !solo_) {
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
          const auto added = coordinator_ ? coordinator_->inject(task, cycle)
                                          : solo_->inject(task, cycle);
          if (!added) {
            control_error("control.task_refused", std::string(coord::to_string(added.error())),
                          cycle);
          }
        }
      },
      *parsed);
}

bool Robot::time_over() const { return world_.play_mode() == rcss::PlayMode::TimeOver; }

void Robot::report_task_events(const std::vector<coord::TaskEvent>& events, int cycle) {
  for (const auto& event : events) {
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
}

void Robot::report(const coord::CoordinatorReport& report, int cycle) {
  for (const auto& utility : report.utilities) {
    telemetry_.emit_fields("utility", cycle,
                           {{"what", utility.what},
                            {"target", utility.target},
                            {"utility", utility.utility},
                            {"wire", utility.wire}});
  }
  for (const auto& bid : report.bids) {
    telemetry_.emit_fields(
        "bid", cycle,
        {{"task", bid.task}, {"unum", bid.unum}, {"utility", bid.utility}, {"own", bid.own}});
  }
  report_task_events(report.task_events, cycle);
  for (const auto& heard : report.heard) {
    telemetry_.emit_fields("heard", cycle,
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
  if (!coordinator_ && !solo_) {
    return output;
  }
  LayerContext context;
  context.outbound = &outbound_;
  if (coordinator_) {
    coordinator_->gen_utility(world);
    report(coordinator_->take_report(), cycle);
    context.task = coordinator_->current_task();
    context.mark = coordinator_->mark_choice();
  } else {
    const auto events = solo_->step(world);
    for (const auto& event : events) {
      if (auto alert = coord::deliberator_alert(event)) {
        layers_->alert({std::move(*alert), event.task});
      }
    }
    report_task_events(events, cycle);
    context.task = solo_->current_task();
  }
  context.heard = std::exchange(heard_for_layers_, {});

  if (world_.self_type().id != layers_type_id_) {
    layers_type_id_ = world_.self_type().id;
    layers_->set_player_type(world_.server_params(), world_.self_type());
  }
  std::vector<LayerEvent> events;
  controller::Action action = layers_->decide(world, context, events);
  if (coordinator_) {
    for (const auto& help : context.help_requests) {
      // Every robot decomposes the same goal into the same ids; a duplicate
      // just means a team-mate's request reached our auction first.
      (void)coordinator_->inject(help, world.cycle);
    }
  }
  // Only the say arbiter talks: the Controller's say channel is not used.
  action.say.reset();
  const auto pick = arbiter_->pick(world, outbound_, coordinator_ ? &*coordinator_ : nullptr);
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
    telemetry_.emit_fields("say", cycle,
                           {{"text", pick.said->text},
                            {"layer", coord::to_string(pick.said->layer)},
                            {"kind", pick.said->kind}});
  }
  std::array<std::uint64_t, coord::kAllLayers.size()> blocked_now{};
  for (const auto& blocked : pick.blocked) {
    ++blocked_now[static_cast<std::size_t>(blocked.layer)];
    telemetry_.emit_fields("blocked", cycle,
                           {{"text", blocked.text},
                            {"layer", coord::to_string(blocked.layer)},
                            {"kind", blocked.kind}});
  }
  // Only the layers that had messages blocked this cycle.
  std::array<telemetry::Field, coord::kAllLayers.size()> blocked_fields{};
  std::size_t blocked_layers = 0;
  for (std::size_t i = 0; i < coord::kAllLayers.size(); ++i) {
    blocked_totals_[i] += blocked_now[i];
    if (blocked_now[i] > 0) {
      blocked_fields[blocked_layers++] = {coord::to_string(coord::kAllLayers[i]), blocked_now[i]};
    }
  }
  const auto counts = telemetry_.counts();
  telemetry_.emit_fields(
      "cycle_stats", cycle,
      {{"decision_us",
        std::chrono::duration_cast<std::chrono::microseconds>(output.decision_time).count()},
       {"situation", world::to_string(world.high_level.situation)},
       {"task", context.task ? telemetry::FieldValue(context.task->id)
                             : telemetry::FieldValue(nullptr)},
       {"blocked", std::span<const telemetry::Field>(blocked_fields.data(), blocked_layers)},
       {"dropped", counts.dropped}});
  return output;
}

}  // namespace hamr::agent::robot
