#include "eval/environment.hpp"

namespace imp {

const Binding* Environment::find_local(std::string_view name) const {
    if (!index_.empty()) {
        auto it = index_.find(std::string(name));
        return it == index_.end() ? nullptr : &bindings_[it->second];
    }
    // The newest binding of a name wins: REPL sessions may bind a name again.
    for (auto it = bindings_.rbegin(); it != bindings_.rend(); ++it)
        if (it->name == name) return &*it;
    return nullptr;
}

const Binding* Environment::find(std::string_view name) const {
    for (const Environment* env = this; env; env = env->parent_.get())
        if (const Binding* b = env->find_local(name)) return b;
    return nullptr;
}

void Environment::define(Binding binding) {
    bindings_.push_back(std::move(binding));
    if (!index_.empty()) {
        index_[bindings_.back().name] = bindings_.size() - 1;
    } else if (bindings_.size() >= kIndexFrom) {
        for (std::size_t i = 0; i < bindings_.size(); ++i) index_[bindings_[i].name] = i;
    }
}

void Environment::truncate(std::size_t size) {
    while (bindings_.size() > size) {
        std::string name = std::move(bindings_.back().name);
        bindings_.pop_back();
        if (index_.empty()) continue;
        index_.erase(name);
        // An older binding of the same name is visible again.
        for (std::size_t i = bindings_.size(); i-- > 0;)
            if (bindings_[i].name == name) {
                index_.emplace(name, i);
                break;
            }
    }
}

void Environment::clear() {
    bindings_.clear();
    index_.clear();
}

std::vector<std::string> Environment::visible_names() const {
    std::vector<std::string> out;
    for (const Environment* env = this; env; env = env->parent_.get())
        for (const Binding& b : env->bindings_) out.push_back(b.name);
    return out;
}

}  // namespace imp
