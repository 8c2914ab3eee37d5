#pragma once
// Simplified tapes shared by every box that proves the same choices on the same tape.
// Boxes of an octree mostly do: a box near one primitive of a union drops the others
// just as its neighbours do, so a mesher that simplified per box would make the same
// tape hundreds of times, each copy costing time and fresh memory. Thread-safe.

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "tape/tape.hpp"

namespace imp {

class SimplificationCache {
public:
    // parent->simplified(choices), made once per parent and choices. The cache keeps
    // each parent alive, so that no other tape can take its address while it lives.
    std::shared_ptr<const Tape> simplified(const std::shared_ptr<const Tape>& parent,
                                           const std::vector<Choice>& choices);

    std::size_t made() const;     // distinct tapes simplified
    std::size_t reused() const;   // calls answered with a tape made before

private:
    struct Entry {
        std::shared_ptr<const Tape> parent;
        std::shared_ptr<const Tape> tape;
    };
    mutable std::mutex mutex_;
    std::unordered_map<std::string, Entry> entries_;   // key: the parent's address, then the choices
    std::size_t reused_ = 0;
};

}  // namespace imp
