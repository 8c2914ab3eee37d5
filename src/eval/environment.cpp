#include "eval/environment.hpp"

namespace imp {

const Binding* Environment::find_local(std::string_view name) const {
    if (!index_.empty()) {
        auto it = index_.find(std::string(name));
        return it == index_.end() ? nullptr : &bindings_[it->second];
    }
    for (const Binding& b : bindings_)
        if (b.name == name) return &b;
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
        index_.emplace(bindings_.back().name, bindings_.size() - 1);
    } else if (bindings_.size() >= kIndexFrom) {
        for (std::size_t i = 0; i < bindings_.size(); ++i) index_.emplace(bindings_[i].name, i);
    }
}

void Environment::truncate(std::size_t size) {
    while (bindings_.size() > size) {
        index_.erase(bindings_.back().name);
        bindings_.pop_back();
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
