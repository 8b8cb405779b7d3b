#pragma once

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "sim/physics/simulator.hpp"
#include "tests/sim/physics/sim_fixture.hpp"

namespace hamr::sim::testing {

// A noiseless match with both teams named, driven by a Simulator, recording
// what the referee says. Derive with TEST_F.
class RefereeFixture : public ::testing::Test {
 protected:
  explicit RefereeFixture(rcss::params::ServerParams params = noiseless_params())
      : world_(make_test_world(params)), sim_(world_, listener_) {}

  // Steps `n` times (finishing each cycle).
  void steps(int n) {
    for (int i = 0; i < n; ++i) {
      sim_.step();
      sim_.finish_cycle();
    }
  }
  bool said(const std::string& message) const {
    return std::find(listener_.messages.begin(), listener_.messages.end(), message) !=
           listener_.messages.end();
  }
  std::string last_message() const {
    return listener_.messages.empty() ? std::string() : listener_.messages.back();
  }

  world::World world_;
  RecordingListener listener_;
  physics::Simulator sim_;
};

}  // namespace hamr::sim::testing
