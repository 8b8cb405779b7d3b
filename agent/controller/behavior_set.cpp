#include "agent/controller/behavior_set.hpp"

#include "rcss/format/number.hpp"

#include <algorithm>

namespace hamr::agent::controller {

namespace {

void describe_node(std::string& out, const Behavior& node) {
  out += node.label();
  out += '=';
  if (node.last_status() == Status::Proposed) {
    rcss::format::append_number(out, node.last_utility());
  } else {
    out += '-';
  }
  const auto children = node.children();
  if (children.empty()) {
    return;
  }
  out += '[';
  for (std::size_t i = 0; i < children.size(); ++i) {
    if (i > 0) {
      out += ' ';
    }
    describe_node(out, *children[i]);
  }
  out += ']';
}

}  // namespace

bool BehaviorSet::set_root(Behavior& root) {
  const bool owned = std::any_of(nodes_.begin(), nodes_.end(),
                                 [&root](const auto& node) { return node.get() == &root; });
  if (!owned) {
    return false;
  }
  root_ = &root;
  return true;
}

Vote BehaviorSet::gen_action(const State& state) {
  if (root_ == nullptr) {
    return Vote{};
  }
  return root_->gen_action(state);
}

Behavior* BehaviorSet::find(std::string_view name) const {
  const auto it = std::find_if(nodes_.begin(), nodes_.end(),
                               [name](const auto& node) { return node->name() == name; });
  return it == nodes_.end() ? nullptr : it->get();
}

std::string BehaviorSet::describe() const {
  std::string out;
  if (root_ != nullptr) {
    describe_node(out, *root_);
  }
  return out;
}

}  // namespace hamr::agent::controller
