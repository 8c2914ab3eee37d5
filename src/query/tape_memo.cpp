#include "query/tape_memo.hpp"

#include "query/query_result.hpp"

namespace imp {

namespace {

// Small enough that a linear scan is cheaper than hashing.
constexpr std::size_t kCapacity = 32;

}  // namespace

Tape compile_tape(const Shape& s) {
    if (!s.graph || s.node == kNoNode) throw QueryError("the shape has no field");
    return Tape::compile(*s.graph, s.node);
}

std::shared_ptr<const Tape> TapeMemo::tape_for(const Shape& s) {
    std::lock_guard lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end();) {
        // A dead graph's address may be reused by a new one: drop its entries.
        if (it->graph.expired()) {
            it = entries_.erase(it);
            continue;
        }
        if (it->address == s.graph.get() && it->node == s.node) {
            entries_.splice(entries_.begin(), entries_, it);
            return entries_.front().tape;
        }
        ++it;
    }
    auto tape = std::make_shared<const Tape>(compile_tape(s));
    entries_.push_front({s.graph, s.graph.get(), s.node, tape});
    if (entries_.size() > kCapacity) entries_.pop_back();
    return tape;
}

std::size_t TapeMemo::size() const {
    std::lock_guard lock(mutex_);
    return entries_.size();
}

void TapeMemo::clear() {
    std::lock_guard lock(mutex_);
    entries_.clear();
}

}  // namespace imp
