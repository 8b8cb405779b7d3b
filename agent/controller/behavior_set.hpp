#pragma once

#include "agent/controller/behavior.hpp"

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace hamr::agent::controller {

// The owner of a behavior tree: it creates and keeps every node (leaves and
// composites), so composites may hold plain pointers to their candidates,
// and it runs the tree from its root once per cycle. Nodes live as long as
// the set; they never move. Not copyable, not thread-safe.
class BehaviorSet {
 public:
  BehaviorSet() = default;
  BehaviorSet(const BehaviorSet&) = delete;
  BehaviorSet& operator=(const BehaviorSet&) = delete;

  // Creates a node of type T (a Behavior) from `args`, owned by this set,
  // and returns it.
  template <class T, class... Args>
  T& emplace(Args&&... args) {
    static_assert(std::is_base_of_v<Behavior, T>, "BehaviorSet holds behaviors");
    auto node = std::make_unique<T>(std::forward<Args>(args)...);
    T& ref = *node;
    nodes_.push_back(std::move(node));
    return ref;
  }

  // Makes `root` the node gen_action() runs. Fails (false) if `root` is not
  // owned by this set.
  [[nodiscard]] bool set_root(Behavior& root);
  [[nodiscard]] Behavior* root() const { return root_; }

  // Runs the root for `state.cycle`; the empty vote when there is no root.
  Vote gen_action(const State& state);

  // The first node called `name`, or nullptr.
  [[nodiscard]] Behavior* find(std::string_view name) const;
  [[nodiscard]] std::size_t size() const { return nodes_.size(); }

  // The tree under the root with each node's last result, for logs and
  // telemetry: `label=U[child child …]`, U the last utility (%g) or `-` when
  // the node declined or was idle, e.g.
  // `root<HighestUtility>=0.8[kick=0.8 dash=0.5 search=-]`. "" without root.
  [[nodiscard]] std::string describe() const;

 private:
  std::vector<std::unique_ptr<Behavior>> nodes_;
  Behavior* root_ = nullptr;
};

}  // namespace hamr::agent::controller
