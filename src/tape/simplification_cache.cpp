#include "tape/simplification_cache.hpp"

#include <cstdint>

namespace imp {

namespace {

std::string key_of(const Tape* parent, const std::vector<Choice>& choices) {
    const auto address = reinterpret_cast<std::uintptr_t>(parent);
    std::string key(reinterpret_cast<const char*>(&address), sizeof address);
    key.append(reinterpret_cast<const char*>(choices.data()), choices.size() * sizeof(Choice));
    return key;
}

}  // namespace

std::shared_ptr<const Tape> SimplificationCache::simplified(const std::shared_ptr<const Tape>& parent,
                                                            const std::vector<Choice>& choices) {
    std::string key = key_of(parent.get(), choices);
    {
        std::lock_guard lock(mutex_);
        if (auto found = entries_.find(key); found != entries_.end()) {
            ++reused_;
            return found->second.tape;
        }
    }
    // Simplified outside the lock, so that threads simplify different boxes at once.
    // Two that race on one key both make it; the first to store it wins.
    auto tape = std::make_shared<const Tape>(parent->simplified(choices));
    std::lock_guard lock(mutex_);
    auto [at, inserted] = entries_.try_emplace(std::move(key), Entry{parent, tape});
    if (!inserted) ++reused_;
    return at->second.tape;
}

std::size_t SimplificationCache::made() const {
    std::lock_guard lock(mutex_);
    return entries_.size();
}

std::size_t SimplificationCache::reused() const {
    std::lock_guard lock(mutex_);
    return reused_;
}

}  // namespace imp
