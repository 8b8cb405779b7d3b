#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hamr::cli::render {

// The thesis' chapter V figures that `experiment report` prints beside
// ours (hamr-thesis.txt: Table 5.2's mean and standard deviation of HAMR's
// score differential against LMA, 30 full games per configuration; Table
// 5.4's χ²; section 5.2.3's game against the Trilearn-like base team;
// Table 5.6's z). Constant data, copied from the text.
struct ThesisArm {
  // The configuration's name in the thesis ("All Layers", "Cont & Seq").
  std::string label;
  // The LMA layers that talk, sorted; empty for the reactive base team.
  std::vector<std::string> lma_comm;
  double mean = 0;
  double sd = 0;
  double chi2 = 0;
};

// Table 5.2's seven rows in the thesis' order, then section 5.2.3's.
[[nodiscard]] const std::vector<ThesisArm>& thesis_arms();

// The thesis row an experiment arm reproduces, if any: the studied team is
// `hamr` and its opponent `lma` with an explicit `options.comm_layers` set
// equal to a row's, or `reactive` (section 5.2.3), both teams of 11 robots
// (the thesis' games; the half time may differ), and no faults (a task
// injected or robots killed: the thesis had none). `arm` is a plan arm as
// the experiment object gives it (left, right team specs); `studied` the
// studied team's name.
[[nodiscard]] std::optional<ThesisArm> thesis_arm_for(const nlohmann::json& arm,
                                                      const std::string& studied);

// Table 5.6's z for "first vs second" (labels as in thesis_arms()), if the
// table has that pair.
[[nodiscard]] std::optional<double> thesis_z(const std::string& first, const std::string& second);

}  // namespace hamr::cli::render
