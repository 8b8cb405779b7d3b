#include "server/match/match_registry.hpp"

#include <atomic>

namespace hamr::server::match {

bool MatchRegistry::add(std::shared_ptr<MatchRunner> runner) {
  std::lock_guard lock(mutex_);
  const long long id = runner->id();
  return runners_.emplace(id, std::move(runner)).second;
}

std::shared_ptr<MatchRunner> MatchRegistry::find(long long id) const {
  std::lock_guard lock(mutex_);
  const auto it = runners_.find(id);
  return it == runners_.end() ? nullptr : it->second;
}

void MatchRegistry::remove(long long id) {
  std::shared_ptr<MatchRunner> dropped;
  {
    std::lock_guard lock(mutex_);
    const auto it = runners_.find(id);
    if (it == runners_.end()) {
      return;
    }
    dropped = std::move(it->second);
    runners_.erase(it);
  }
  // The runner (and what it kills) goes outside the lock.
}

std::vector<std::shared_ptr<MatchRunner>> MatchRegistry::all() const {
  std::lock_guard lock(mutex_);
  std::vector<std::shared_ptr<MatchRunner>> result;
  result.reserve(runners_.size());
  for (const auto& [id, runner] : runners_) {
    result.push_back(runner);
  }
  return result;
}

int MatchRegistry::running() const {
  int count = 0;
  for (const auto& runner : all()) {
    const MatchStatus status = runner->info().status;
    if (status == MatchStatus::Starting || status == MatchStatus::Running) {
      ++count;
    }
  }
  return count;
}

void MatchRegistry::stop_all(std::function<void()> done) {
  const auto runners = all();
  if (runners.empty()) {
    if (done) {
      done();
    }
    return;
  }
  // Shared by the runners' completion handlers: the last one calls `done`.
  auto remaining = std::make_shared<std::atomic<std::size_t>>(runners.size());
  auto shared_done = std::make_shared<std::function<void()>>(std::move(done));
  for (const auto& runner : runners) {
    runner->stop();
    runner->when_done([remaining, shared_done] {
      if (remaining->fetch_sub(1) == 1 && *shared_done) {
        (*shared_done)();
      }
    });
  }
}

}  // namespace hamr::server::match
