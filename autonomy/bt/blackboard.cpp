#include "autonomy/bt/blackboard.hpp"

namespace msh::autonomy::bt {

std::shared_ptr<Blackboard> Blackboard::create(std::shared_ptr<Blackboard> parent) {
  return std::shared_ptr<Blackboard>(new Blackboard(std::move(parent)));
}

Blackboard* Blackboard::root() {
  Blackboard* b = this;
  while (b->parent_)
    b = b->parent_.get();
  return b;
}

void Blackboard::add_remap(std::string internal, std::string external) {
  remaps_[std::move(internal)] = std::move(external);
}

const std::string* Blackboard::remapped(std::string_view key) const {
  const auto it = remaps_.find(key);
  return it == remaps_.end() ? nullptr : &it->second;
}

BlackboardEntry* Blackboard::find_entry(std::string_view key) {
  return const_cast<BlackboardEntry*>(std::as_const(*this).find_entry(key));
}

const BlackboardEntry* Blackboard::find_entry(std::string_view key) const {
  if (!key.empty() && key.front() == '@') {
    const Blackboard* b = this;
    while (b->parent_)
      b = b->parent_.get();
    return b->find_entry(key.substr(1));
  }
  if (const auto it = entries_.find(key); it != entries_.end()) return it->second.get();
  if (parent_) {
    if (const std::string* ext = remapped(key)) return parent_->find_entry(*ext);
    if (autoremap_ && !key.empty() && key.front() != '_') return parent_->find_entry(key);
  }
  return nullptr;
}

BlackboardEntry* Blackboard::get_or_create_entry(std::string_view key) {
  if (!key.empty() && key.front() == '@') return root()->get_or_create_entry(key.substr(1));
  if (const auto it = entries_.find(key); it != entries_.end()) return it->second.get();
  if (parent_) {
    if (const std::string* ext = remapped(key)) return parent_->get_or_create_entry(*ext);
    if (autoremap_ && !key.empty() && key.front() != '_') return parent_->get_or_create_entry(key);
  }
  auto e = std::make_unique<BlackboardEntry>();
  e->key = std::string(key);
  BlackboardEntry* raw = e.get();
  entries_.emplace(std::string(key), std::move(e));
  return raw;
}

std::vector<std::string> Blackboard::keys() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& [k, e] : entries_)
    out.push_back(k);
  return out;
}

}  // namespace msh::autonomy::bt
