#include "sim/sensors/visual.hpp"

#include <cmath>

#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"
#include "rcss/geometry/landmarks.hpp"
#include "sim/sensors/see_schedule.hpp"
#include "sim/sensors/text_format.hpp"

namespace hamr::sim::sensors {

namespace {

using rcss::geometry::angle_of;
using rcss::geometry::kPi;
using rcss::geometry::kPitchHalfLength;
using rcss::geometry::kPitchHalfWidth;
using rcss::geometry::normalize_rad;
using rcss::geometry::polar;
// rcssserver Player's own (pre-v18) far lengths for numbers/velocities and
// for team names.
constexpr double kOldUnumFar = 20.0;
constexpr double kOldUnumTooFar = 40.0;
constexpr double kOldTeamFar = 40.0;
constexpr double kOldTeamTooFar = 60.0;
// Smallest pointing-direction noise: half of 2.5°.
constexpr double kMinPointNoise = 2.5 * rcss::geometry::kDegToRad * 0.5;

// Everything about the observer a see needs, computed once per message.
class SeeContext {
 public:
  SeeContext(const world::World& world, const world::Player& self, std::mt19937& rng,
             std::string& out)
      : world_(world),
        self_(self),
        type_(world.type_of(self)),
        rng_(rng),
        out_(out),
        half_angle_(visible_angle(world.params, self) * 0.5),
        high_(self.view_quality == world::ViewQuality::High),
        gaussian_(self.gaussian_see),
        v18_(self.version >= 18),
        long_names_(self.version < 6),
        round_dirs_(self.version >= 7),
        focus_(self.version >= 18
                   ? Eigen::Vector2d(self.pos + polar(self.focus_dist,
                                                      normalize_rad(self.head() + self.focus_dir)))
                   : self.pos) {}

  void render() {
    out_ += "(see ";
    append_int(out_, world_.time);
    for (const rcss::geometry::Landmark& landmark : rcss::geometry::landmarks()) {
      landmark_object(landmark);
    }
    ball();
    for (const world::Player& p : world_.players) {
      if (p.connected && !(p.side == self_.side && p.unum == self_.unum)) {
        player(p);
      }
    }
    lines();
    out_.push_back(')');
  }

 private:
  // Direction of `pos` relative to the observer's head (calcRadDir).
  double rad_dir(const Eigen::Vector2d& pos) const {
    return normalize_rad(normalize_rad(angle_of(pos - self_.pos) - self_.body) - self_.neck);
  }
  int deg(double radians) const {
    return round_dirs_ ? rounded_degrees(radians) : truncated_degrees(radians);
  }

  // rcssserver `decide`: true with probability `prob` (clipped to [0, 1]).
  bool decide(double prob) {
    if (prob >= 1.0) {
      return true;
    }
    if (!(prob > 0.0)) {
      return false;
    }
    return std::bernoulli_distribution(prob)(rng_);
  }

  double noisy_distance(double actual, double focus, bool landmark) {
    const rcss::params::ServerParams& sp = world_.params;
    if (gaussian_) {
      const double rate = landmark ? type_.land_dist_noise_rate : type_.dist_noise_rate;
      const double focus_rate =
          landmark ? type_.land_focus_dist_noise_rate : type_.focus_dist_noise_rate;
      const double std_dev = actual * rate + focus * focus_rate;
      if (!(std_dev > 0.0)) {
        return std::max(0.0, actual);
      }
      return std::max(0.0, std::normal_distribution<double>(actual, std_dev)(rng_));
    }
    return observed_distance(actual, focus, landmark ? sp.quantize_step_l : sp.quantize_step);
  }

  struct Change {
    double dist = 0.0;
    double dir = 0.0;
  };
  Change velocity_change(const Eigen::Vector2d& obj_vel, const Eigen::Vector2d& obj_pos,
                         double actual, double noisy) const {
    if (actual == 0.0) {
      return {};
    }
    const Eigen::Vector2d v = obj_vel - self_.vel;
    const Eigen::Vector2d e = (obj_pos - self_.pos) / actual;
    double dist_chg = v.x() * e.x() + v.y() * e.y();
    double dir_chg = v.y() * e.x() - v.x() * e.y();
    dir_chg /= actual;
    dir_chg *= rcss::geometry::kRadToDeg;
    dir_chg = dir_chg == 0.0 ? 0.0 : quantize(dir_chg, 0.1);
    if (gaussian_) {
      dist_chg *= noisy / actual;
      dist_chg = quantize(dist_chg, 0.01);
    } else {
      dist_chg = noisy * quantize(dist_chg / actual, 0.02);
    }
    return {dist_chg, dir_chg};
  }

  static double far_prob(double dist, double far, double too_far) {
    return (dist - far) / (too_far - far);
  }

  void open_object(std::string_view name) {
    out_ += " (";
    out_ += name;
  }
  void open_named(std::string_view bare_name) {
    out_ += " ((";
    out_ += bare_name;
    out_.push_back(')');
  }
  void close_object() { out_.push_back(')'); }
  void dist_dir(double dist, int dir) {
    append_sp(out_, dist);
    append_sp_int(out_, dir);
  }

  std::string_view close_name(bool flag, bool goal, bool ball) const {
    if (long_names_) {
      return ball ? "(Ball)" : goal ? "(Goal)" : flag ? "(Flag)" : "(Player)";
    }
    return ball ? "(B)" : goal ? "(G)" : flag ? "(F)" : "(P)";
  }

  void landmark_object(const rcss::geometry::Landmark& lm) {
    const bool goal = lm.kind == rcss::geometry::LandmarkKind::Goal;
    const std::string_view name = long_names_ ? lm.long_name : lm.name;
    const double ang = rad_dir(lm.position);
    const double actual = (self_.pos - lm.position).norm();
    if (!high_) {
      if (std::fabs(ang) < half_angle_ && actual < type_.flag_max_observation_length) {
        open_named(name);
        append_sp_int(out_, deg(ang));
        close_object();
      } else if (actual <= world_.params.visible_distance) {
        open_object(close_name(true, goal, false));
        append_sp_int(out_, deg(ang));
        close_object();
      }
      return;
    }
    const bool visible = std::fabs(ang) < half_angle_ && actual < type_.flag_max_observation_length;
    if (!visible && actual > world_.params.visible_distance && !gaussian_) {
      return;  // unseen; only the Gaussian model must still draw its noise
    }
    const double noisy = noisy_distance(actual, (lm.position - focus_).norm(), true);
    if (visible) {
      const double prob = v18_ ? far_prob(noisy, type_.flag_chg_far_length,
                                          type_.flag_chg_too_far_length)
                               : far_prob(noisy, kOldUnumFar, kOldUnumTooFar);
      open_named(name);
      dist_dir(noisy, deg(ang));
      if (!decide(prob)) {
        const Change c = velocity_change(Eigen::Vector2d::Zero(), lm.position, actual, noisy);
        append_sp(out_, c.dist);
        append_sp(out_, c.dir);
      }
      close_object();
    } else if (actual <= world_.params.visible_distance) {
      open_object(close_name(true, goal, false));
      dist_dir(noisy, deg(ang));
      close_object();
    }
  }

  void ball() {
    const world::Ball& b = world_.ball;
    const std::string_view name = long_names_ ? "(ball)" : "(b)";
    const double ang = rad_dir(b.pos);
    const double actual = (self_.pos - b.pos).norm();
    if (!high_) {
      if (std::fabs(ang) < half_angle_ && actual < type_.ball_max_observation_length) {
        open_object(name);
        append_sp_int(out_, deg(ang));
        close_object();
      } else if (actual <= world_.params.visible_distance) {
        open_object(close_name(false, false, true));
        append_sp_int(out_, deg(ang));
        close_object();
      }
      return;
    }
    const bool visible = std::fabs(ang) < half_angle_ && actual < type_.ball_max_observation_length;
    if (!visible && actual > world_.params.visible_distance && !gaussian_) {
      return;
    }
    const double noisy = noisy_distance(actual, (b.pos - focus_).norm(), false);
    if (visible) {
      const double prob =
          v18_ ? far_prob(noisy, type_.ball_vel_far_length, type_.ball_vel_too_far_length)
               : far_prob(noisy, kOldUnumFar, kOldUnumTooFar);
      open_object(name);
      dist_dir(noisy, deg(ang));
      if (!decide(prob)) {
        const Change c = velocity_change(b.vel, b.pos, actual, noisy);
        append_sp(out_, c.dist);
        append_sp(out_, c.dir);
      }
      close_object();
    } else if (actual <= world_.params.visible_distance) {
      open_object(close_name(false, false, true));
      dist_dir(noisy, deg(ang));
      close_object();
    }
  }

  // `(p "TEAM" N[ goalie])`, `(p "TEAM")` or `(p)` (long forms for v < 6).
  void player_name(const world::Player& p, bool with_team, bool with_unum) {
    out_ += " (";
    if (!with_team) {
      out_ += long_names_ ? "(player)" : "(p)";
      return;
    }
    const std::string& team = shown_team_name(world_, p.side, self_.side);
    if (with_unum) {
      append_player_name(out_, world_, p, self_.side, long_names_);
      return;
    }
    out_ += long_names_ ? "(player " : "(p \"";
    out_ += team;
    out_ += long_names_ ? ")" : "\")";
  }

  // The noisy direction the seen player points at, relative to the
  // observer's head (v8+), drawn from `rng`.
  int point_direction(const world::Player& p) {
    const double dir = normalize_rad(angle_of(*p.arm_target - p.pos) - p.head()) + p.head() -
                       self_.body - self_.neck;
    double sigma = (self_.pos - p.pos).norm() / type_.team_too_far_length;
    sigma = std::pow(sigma, 4);
    sigma *= kPi - kMinPointNoise;
    sigma += kMinPointNoise;
    return deg(normalize_rad(std::normal_distribution<double>(dir, sigma)(rng_)));
  }

  // The v8+ extras after a player's numbers: pointing direction and t/k.
  void player_extras(const world::Player& p) {
    if (self_.version < 8) {
      return;
    }
    if (p.arm_target) {
      append_sp_int(out_, point_direction(p));
    }
    if (p.tackle_cycles > 0) {
      out_ += " t";
    } else if (self_.version >= 13 && p.kicked_last_cycle) {
      out_ += " k";
    }
  }

  void player(const world::Player& p) {
    const double ang = rad_dir(p.pos);
    const double actual = (self_.pos - p.pos).norm();
    const bool visible =
        std::fabs(ang) < half_angle_ && actual < type_.player_max_observation_length;
    if (!high_) {
      if (visible) {
        const double noisy = noisy_distance(actual, (p.pos - focus_).norm(), false);
        const bool no_team = decide(team_prob(noisy));
        const bool no_unum = !no_team && decide(unum_prob(noisy));
        player_name(p, !no_team, !no_unum);
        append_sp_int(out_, deg(ang));
        close_object();
      } else if (actual <= world_.params.visible_distance) {
        open_object(close_name(false, false, false));
        append_sp_int(out_, deg(ang));
        close_object();
      }
      return;
    }
    if (!visible && actual > world_.params.visible_distance && !gaussian_) {
      return;
    }
    const double noisy = noisy_distance(actual, (p.pos - focus_).norm(), false);
    if (visible) {
      if (decide(team_prob(noisy))) {
        player_name(p, false, false);
        dist_dir(noisy, deg(ang));
      } else if (decide(unum_prob(noisy))) {
        player_name(p, true, false);
        dist_dir(noisy, deg(ang));
        player_extras(p);
      } else {
        const Change c = velocity_change(p.vel, p.pos, actual, noisy);
        player_name(p, true, true);
        dist_dir(noisy, deg(ang));
        append_sp(out_, c.dist);
        append_sp(out_, c.dir);
        if (self_.version >= 4) {
          append_sp_int(out_, deg(normalize_rad(p.body - self_.body - self_.neck)));
        }
        if (self_.version >= 5) {
          append_sp_int(out_, deg(normalize_rad(p.neck + p.body - self_.body - self_.neck)));
        }
        player_extras(p);
      }
      close_object();
    } else if (actual <= world_.params.visible_distance) {
      open_object(close_name(false, false, false));
      dist_dir(noisy, deg(ang));
      close_object();
    }
  }

  double team_prob(double noisy) const {
    return v18_ ? far_prob(noisy, type_.team_far_length, type_.team_too_far_length)
                : far_prob(noisy, kOldTeamFar, kOldTeamTooFar);
  }
  double unum_prob(double noisy) const {
    return v18_ ? far_prob(noisy, type_.unum_far_length, type_.unum_too_far_length)
                : far_prob(noisy, kOldUnumFar, kOldUnumTooFar);
  }

  // The four lines in order l, r, t, b: only those the central ray of sight
  // crosses, one inside the pitch, up to two outside (rcssserver sendLines).
  void lines() {
    const bool inside = std::fabs(self_.pos.x()) < kPitchHalfLength &&
                        std::fabs(self_.pos.y()) < kPitchHalfWidth;
    const int max_lines = inside ? 1 : 2;
    int count = 0;
    for (const rcss::geometry::Line& line : rcss::geometry::lines()) {
      if (count < max_lines && line_object(line)) {
        ++count;
      }
    }
  }

  bool line_object(const rcss::geometry::Line& line) {
    const Eigen::Vector2d& pos = self_.pos;
    const bool vertical = line.start.x() == line.end.x();
    double normal = 0.0;
    double to_line = 0.0;
    double start = 0.0;
    double stop = 0.0;
    if (vertical) {
      const double x = line.start.x();
      normal = x < 0.0 ? (pos.x() < x ? 0.0 : kPi) : (pos.x() > x ? kPi : 0.0);
      to_line = x - pos.x();
      start = -kPitchHalfWidth;
      stop = kPitchHalfWidth;
    } else {
      const double y = line.start.y();
      normal = y < 0.0 ? (pos.y() < y ? kPi * 0.5 : -kPi * 0.5)
                       : (pos.y() > y ? -kPi * 0.5 : kPi * 0.5);
      to_line = y - pos.y();
      start = -kPitchHalfLength;
      stop = kPitchHalfLength;
    }
    const double sight = normalize_rad(normal - self_.body - self_.neck);
    if (std::fabs(sight) >= kPi * 0.5) {
      return false;
    }
    double intersect = to_line * std::tan(sight);
    intersect = vertical ? pos.y() - intersect : intersect + pos.x();
    if (intersect < start || intersect > stop) {
      return false;
    }
    const int dir = deg(sight > 0 ? sight - kPi * 0.5 : sight + kPi * 0.5);
    open_named(long_names_ ? line.long_name : line.name);
    if (high_) {
      const double dist = quantize(
          std::exp(quantize(std::log(std::fabs(to_line / std::cos(sight)) + kEps),
                            world_.params.quantize_step_l)),
          0.1);
      append_sp(out_, dist);
    }
    append_sp_int(out_, dir);
    close_object();
    return true;
  }

  const world::World& world_;
  const world::Player& self_;
  const rcss::params::PlayerType& type_;
  std::mt19937& rng_;
  std::string& out_;
  double half_angle_;
  bool high_;
  bool gaussian_;
  bool v18_;
  bool long_names_;
  bool round_dirs_;
  Eigen::Vector2d focus_;
};

}  // namespace

double quantize_log(double distance, double step) {
  return std::exp(quantize(std::log(distance + kEps), step));
}

double observed_distance(double distance, double focus_dist, double step) {
  const double q = quantize_log(distance, step);
  const double qf = quantize_log(focus_dist, step);
  const double observed = std::max(0.0, distance - ((focus_dist - qf) + (distance - q)) / 2.0);
  return quantize(observed, 0.1);
}

void render_see(std::string& out, const world::World& world, const world::Player& observer,
                std::mt19937& rng) {
  SeeContext(world, observer, rng, out).render();
}

}  // namespace hamr::sim::sensors
