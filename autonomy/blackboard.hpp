#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "autonomy/bt/blackboard.hpp"

namespace msh::autonomy {

/// The blackboard shared across the FSM's states (landing sites, mission progress, ...): the
/// root scope under which every state's tree is created, so a tree reaches it as `{@key}`
/// (BT.CPP v4's root-blackboard syntax) and C++ code through get/set. Single threaded.
class GlobalBlackboard {
 public:
  GlobalBlackboard();

  /// The scope to pass as parent to bt::Factory::create_tree.
  [[nodiscard]] const std::shared_ptr<bt::Blackboard>& scope() const { return scope_; }

  /// Writes `value` under `key` (throws bt::BlackboardError on a type mismatch).
  template <class T>
  void set(std::string_view key, const T& value) {
    scope_->set(key, value);
  }
  /// The value under `key`, or nullopt when absent / never written.
  template <class T>
  [[nodiscard]] std::optional<T> get(std::string_view key) const {
    return scope_->get<T>(key);
  }
  /// Pointer to the stored value (no copy), or nullptr.
  template <class T>
  [[nodiscard]] const T* get_ptr(std::string_view key) const {
    return scope_->get_ptr<T>(key);
  }
  /// True when `key` exists and was written.
  [[nodiscard]] bool has(std::string_view key) const;
  /// Keys, sorted.
  [[nodiscard]] std::vector<std::string> keys() const { return scope_->keys(); }

 private:
  std::shared_ptr<bt::Blackboard> scope_;
};

}  // namespace msh::autonomy
