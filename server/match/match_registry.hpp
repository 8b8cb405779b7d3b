#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "server/match/match_runner.hpp"

namespace hamr::server::match {

// The matches this manager runs, by id. Holds the runners (shared_ptr) so
// they live until removed; finished runners stay until remove() so their
// state can still be read.
//
// Thread-safety: every method is safe from any thread.
class MatchRegistry {
 public:
  // Adds `runner` under runner->id(); replaces nothing: false when the id is taken.
  bool add(std::shared_ptr<MatchRunner> runner);
  // The runner of match `id`, or null.
  std::shared_ptr<MatchRunner> find(long long id) const;
  // Drops the runner of `id` (its processes die with it if still running).
  void remove(long long id);
  // Every runner, by id.
  std::vector<std::shared_ptr<MatchRunner>> all() const;
  // Matches whose status is starting or running.
  int running() const;

  // Stops every match and calls `done` once every process of every runner
  // is gone: on the strand of the runner that finished last, or right here
  // when there are no runners.
  void stop_all(std::function<void()> done);

 private:
  mutable std::mutex mutex_;
  std::map<long long, std::shared_ptr<MatchRunner>> runners_;
};

}  // namespace hamr::server::match
