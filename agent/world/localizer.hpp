#pragma once

#include <optional>

#include <Eigen/Core>

#include "rcss/params/server_params.hpp"
#include "rcss/sensors/see.hpp"
#include "rcss/side.hpp"

namespace hamr::agent::world {

// Self-localisation from one see message: the flags and goals it names and
// the lines it reports. Landmarks are taken into the robot's team frame
// (mirrored for the right side), the head direction comes from the lines (or
// from pairs of flags), and a weighted least-squares fit (Gauss-Newton over
// x, y and head direction) uses every landmark's distance and direction,
// each weighted by its quantisation error: distances are quantised in log
// space by quantize_step_l and rounded to 0.1 m, directions rounded to 1°.
// A prior (the prediction from the motion model) keeps the fit defined when
// few landmarks are seen. Pure functions; thread-safe.
class Localizer {
 public:
  // Pose in the team frame; angles in radians.
  struct Fix {
    Eigen::Vector2d position{0.0, 0.0};
    double head = 0.0;
    // Landmarks (flags, goals, lines) the fit used.
    int landmarks = 0;
    // Rough 1-sigma error of the position (m), from the fit's covariance.
    double position_sigma = 0.0;
  };

  // What the robot expects before looking: its predicted pose and how far
  // off it may be (1 sigma).
  struct Prior {
    Eigen::Vector2d position{0.0, 0.0};
    double head = 0.0;
    double position_sigma = 5.0;
    double head_sigma = 0.2;
  };

  // The pose that explains `see` best for a robot playing on `side`, or
  // nullopt when the see has too little to go on: no known landmark, or
  // (without a prior) fewer than two flags with distances and no line.
  // Close objects `(F)` `(G)`, unknown names and low-quality entries without
  // a distance are used as far as they carry information.
  [[nodiscard]] static std::optional<Fix> locate(const rcss::sensors::See& see, rcss::Side side,
                                                 const rcss::params::ServerParams& params,
                                                 const std::optional<Prior>& prior);
};

}  // namespace hamr::agent::world
