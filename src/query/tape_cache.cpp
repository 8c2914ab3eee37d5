#include "query/tape_cache.hpp"

#include <list>
#include <mutex>

#include "query/query_result.hpp"

namespace imp {

namespace {

struct Entry {
    std::weak_ptr<Graph> graph;   // weak, so the cache never keeps a script's graph alive
    const Graph* address;
    NodeId node;
    std::shared_ptr<const Tape> tape;
};

// Most recently used first; small enough that a linear scan is cheaper than hashing.
constexpr std::size_t kCapacity = 32;

std::mutex cache_mutex;
std::list<Entry> cache;

}  // namespace

std::shared_ptr<const Tape> tape_for(const Shape& s) {
    if (!s.graph || s.node == kNoNode) throw QueryError("the shape has no field");
    std::lock_guard lock(cache_mutex);
    for (auto it = cache.begin(); it != cache.end();) {
        // A dead graph's address may be reused by a new one: drop its entries.
        if (it->graph.expired()) { it = cache.erase(it); continue; }
        if (it->address == s.graph.get() && it->node == s.node) {
            cache.splice(cache.begin(), cache, it);
            return cache.front().tape;
        }
        ++it;
    }
    auto tape = std::make_shared<const Tape>(Tape::compile(*s.graph, s.node));
    cache.push_front({s.graph, s.graph.get(), s.node, tape});
    if (cache.size() > kCapacity) cache.pop_back();
    return tape;
}

std::size_t cached_tape_count() {
    std::lock_guard lock(cache_mutex);
    return cache.size();
}

void clear_tape_cache() {
    std::lock_guard lock(cache_mutex);
    cache.clear();
}

}  // namespace imp
