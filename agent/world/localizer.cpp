#include "agent/world/localizer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"
#include "rcss/geometry/landmarks.hpp"

namespace hamr::agent::world {

namespace {

using rcss::geometry::angle_of;
using rcss::geometry::deg_to_rad;
using rcss::geometry::kPi;
using rcss::geometry::normalize_rad;
using rcss::geometry::polar;

// Rounding to an integer degree: a uniform error of ±0.5°.
const double kDirectionSigma = deg_to_rad(1.0) / std::sqrt(12.0);
// Rounding to 0.1 m.
const double kRoundingSigma = 0.1 / std::sqrt(12.0);
constexpr int kIterations = 10;
// No landmark is farther than this from anywhere a player can stand; a
// larger distance is not a real observation.
constexpr double kMaxLandmarkDistance = 150.0;
// A fit whose landmark residuals average more than this many sigmas
// (squared) does not explain the see: rejected.
constexpr double kMaxMeanChiSquare = 100.0;

struct Observation {
  Eigen::Vector2d landmark;  // team frame
  std::optional<double> distance;
  double direction = 0.0;  // radians, relative to the head
};

// The landmark whose short or long name is `name`, by a hash look-up (a
// see names ~20 flags, a linear scan compared each with ~110 names). Built
// once from the table in its order, keeping the first landmark of a name.
const rcss::geometry::Landmark* landmark_named(std::string_view name) {
  static const auto by_name = [] {
    std::unordered_map<std::string_view, const rcss::geometry::Landmark*> names;
    for (const rcss::geometry::Landmark& landmark : rcss::geometry::landmarks()) {
      names.try_emplace(landmark.name, &landmark);
      names.try_emplace(landmark.long_name, &landmark);
    }
    return names;
  }();
  const auto found = by_name.find(name);
  return found == by_name.end() ? nullptr : found->second;
}

const rcss::geometry::Line* line_named(std::string_view name) {
  for (const rcss::geometry::Line& line : rcss::geometry::lines()) {
    if (line.name == name || line.long_name == name) {
      return &line;
    }
  }
  return nullptr;
}

// The head direction a line reported at `direction` implies (team frame).
// The server measures the angle between the head and the normal pointing
// from the observer to the line; which way that normal points depends on
// the side of the line the observer stands, taken from `position` (the
// pitch centre when nothing is known, i.e. inside the pitch).
double head_from_line(const rcss::geometry::Line& line, rcss::Side side, double direction,
                      const Eigen::Vector2d& position) {
  const Eigen::Vector2d start = rcss::geometry::side_frame(side, line.start);
  const Eigen::Vector2d end = rcss::geometry::side_frame(side, line.end);
  double normal = 0.0;
  if (start.x() == end.x()) {
    normal = position.x() < start.x() ? 0.0 : kPi;
  } else {
    normal = position.y() < start.y() ? kPi * 0.5 : -kPi * 0.5;
  }
  const double sight = direction < 0.0 ? direction + kPi * 0.5 : direction - kPi * 0.5;
  return normalize_rad(normal - sight);
}

// Mean of angles, by their unit vectors.
double mean_angle(const std::vector<double>& angles) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (double a : angles) {
    sum += polar(1.0, a);
  }
  return angle_of(sum);
}

double distance_sigma(double distance, const rcss::params::ServerParams& params) {
  // Log-space quantisation: a relative error uniform in ±step/2; the
  // Gaussian see model's sigma (land rates, focus at the observer) as a
  // floor, whichever model the server uses.
  const double quantised = distance * params.quantize_step_l / std::sqrt(12.0);
  const double gaussian =
      distance * (params.land_dist_noise_rate + params.land_focus_dist_noise_rate);
  const double model = std::max(quantised, gaussian);
  return std::sqrt(model * model + kRoundingSigma * kRoundingSigma);
}

}  // namespace

std::optional<Localizer::Fix> Localizer::locate(const rcss::sensors::See& see, rcss::Side side,
                                                const rcss::params::ServerParams& params,
                                                const std::optional<Prior>& prior) {
  // Sized once: a see names at most its objects (growing one by one cost
  // several allocations a see).
  std::vector<Observation> flags;
  flags.reserve(see.objects.size());
  std::vector<std::pair<const rcss::geometry::Line*, double>> seen_lines;
  seen_lines.reserve(rcss::geometry::lines().size());
  for (const rcss::sensors::SeenObject& object : see.objects) {
    if (object.close || !object.direction) {
      continue;
    }
    const double direction = deg_to_rad(*object.direction);
    if (object.kind == rcss::sensors::ObjectKind::Flag ||
        object.kind == rcss::sensors::ObjectKind::Goal) {
      if (object.distance &&
          !(*object.distance >= 0.0 && *object.distance <= kMaxLandmarkDistance)) {
        continue;
      }
      if (const rcss::geometry::Landmark* landmark = landmark_named(object.name)) {
        flags.push_back({rcss::geometry::side_frame(side, landmark->position), object.distance,
                         direction});
      }
    } else if (object.kind == rcss::sensors::ObjectKind::Line) {
      if (const rcss::geometry::Line* line = line_named(object.name)) {
        seen_lines.emplace_back(line, direction);
      }
    }
  }
  if (flags.empty()) {
    return std::nullopt;
  }

  // A reference head: the prior's, else the rotation that maps the relative
  // offset of the widest pair of flags onto their global offset.
  std::optional<double> reference;
  if (prior) {
    reference = prior->head;
  } else {
    double best = 0.0;
    for (std::size_t i = 0; i < flags.size(); ++i) {
      for (std::size_t j = i + 1; j < flags.size(); ++j) {
        if (!flags[i].distance || !flags[j].distance) {
          continue;
        }
        const Eigen::Vector2d global = flags[j].landmark - flags[i].landmark;
        const Eigen::Vector2d relative = polar(*flags[j].distance, flags[j].direction) -
                                         polar(*flags[i].distance, flags[i].direction);
        if (global.norm() > best && relative.norm() > 1e-6) {
          best = global.norm();
          reference = normalize_rad(angle_of(global) - angle_of(relative));
        }
      }
    }
  }
  // Each line gives the head up to which side of the line we stand on: of
  // the two, the one nearer the reference (inside the pitch without one).
  const Eigen::Vector2d side_hint = prior ? prior->position : Eigen::Vector2d::Zero();
  std::vector<double> line_heads;
  line_heads.reserve(seen_lines.size());
  for (const auto& [line, direction] : seen_lines) {
    double line_head = head_from_line(*line, side, direction, side_hint);
    if (reference && std::fabs(normalize_rad(line_head - *reference)) > kPi * 0.5) {
      line_head = normalize_rad(line_head + kPi);
    }
    line_heads.push_back(line_head);
  }
  std::optional<double> head = reference;
  if (!line_heads.empty()) {
    head = mean_angle(line_heads);
  }
  if (!head) {
    return std::nullopt;
  }

  // Initial position: each flag seen with a distance, weighted by 1/sigma².
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double weights = 0.0;
  for (const Observation& flag : flags) {
    if (flag.distance) {
      const double sigma = distance_sigma(*flag.distance, params);
      const double w = 1.0 / (sigma * sigma);
      position += w * (flag.landmark - polar(*flag.distance, *head + flag.direction));
      weights += w;
    }
  }
  if (weights > 0.0) {
    position /= weights;
  } else if (prior) {
    position = prior->position;
  } else {
    return std::nullopt;
  }

  // Gauss-Newton on (x, y, head): residuals scaled by their sigmas.
  Eigen::Vector3d x(position.x(), position.y(), *head);
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  double chi_square = 0.0;
  int residuals = 0;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    normal.setZero();
    chi_square = 0.0;
    residuals = 0;
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    const auto add = [&](const Eigen::Vector3d& jacobian, double residual, double sigma) {
      const double w = 1.0 / (sigma * sigma);
      normal += w * jacobian * jacobian.transpose();
      gradient += w * jacobian * residual;
      chi_square += w * residual * residual;
      ++residuals;
    };
    const Eigen::Vector2d p = x.head<2>();
    for (const Observation& flag : flags) {
      const Eigen::Vector2d u = flag.landmark - p;
      const double d2 = std::max(u.squaredNorm(), 1e-6);
      const double d = std::sqrt(d2);
      if (flag.distance) {
        add(Eigen::Vector3d(-u.x() / d, -u.y() / d, 0.0), *flag.distance - d,
            distance_sigma(*flag.distance, params));
      }
      add(Eigen::Vector3d(u.y() / d2, -u.x() / d2, -1.0),
          normalize_rad(flag.direction - (angle_of(u) - x.z())), kDirectionSigma);
    }
    for (double line_head : line_heads) {
      add(Eigen::Vector3d(0.0, 0.0, 1.0), normalize_rad(line_head - x.z()), kDirectionSigma);
    }
    const double landmark_chi_square = chi_square;
    const int landmark_residuals = residuals;
    if (prior) {
      add(Eigen::Vector3d(1.0, 0.0, 0.0), prior->position.x() - p.x(), prior->position_sigma);
      add(Eigen::Vector3d(0.0, 1.0, 0.0), prior->position.y() - p.y(), prior->position_sigma);
      add(Eigen::Vector3d(0.0, 0.0, 1.0), normalize_rad(prior->head - x.z()), prior->head_sigma);
    }
    // The prior is left out of the consistency check: a wrong prediction
    // (a collision, the referee moving us) must not reject a good see.
    chi_square = landmark_chi_square;
    residuals = landmark_residuals;
    const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
    if (solver.info() != Eigen::Success || !solver.isPositive()) {
      return std::nullopt;
    }
    const Eigen::Vector3d step = solver.solve(gradient);
    if (!step.allFinite()) {
      return std::nullopt;
    }
    x += step;
    x.z() = normalize_rad(x.z());
    if (step.head<2>().norm() < 1e-5 && std::fabs(step.z()) < 1e-7) {
      break;
    }
  }
  const Eigen::Vector2d fixed = x.head<2>();
  if (!fixed.allFinite() || chi_square > kMaxMeanChiSquare * static_cast<double>(residuals) ||
      !rcss::geometry::in_pitch(fixed, rcss::geometry::kPitchMargin + 10.0)) {
    return std::nullopt;
  }

  Fix fix;
  fix.position = fixed;
  fix.head = x.z();
  fix.landmarks = static_cast<int>(flags.size() + line_heads.size());
  const Eigen::Matrix3d covariance = normal.inverse();
  fix.position_sigma = std::sqrt(std::max(0.0, covariance(0, 0) + covariance(1, 1)));
  return fix;
}

}  // namespace hamr::agent::world
