#include "eval/environment.hpp"

#include <cctype>

#include "source/suggest.hpp"

namespace imp {

namespace {

// The buckets of names `length` long whose first (end 0) or last (end 1) letter,
// ignoring case, is `letter`.
std::uint64_t bucket_key(std::size_t length, int end, char letter) {
    auto lower = static_cast<std::uint64_t>(std::tolower(static_cast<unsigned char>(letter)));
    return (static_cast<std::uint64_t>(length) << 9) | (static_cast<std::uint64_t>(end) << 8) | lower;
}

}  // namespace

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
        index_binding(bindings_.size() - 1);
    } else if (bindings_.size() >= kIndexFrom) {
        for (std::size_t i = 0; i < bindings_.size(); ++i) index_binding(i);
    }
}

void Environment::index_binding(std::size_t position) {
    const std::string& name = bindings_[position].name;
    index_[name] = position;
    if (name.empty() || name.size() > kMaxSuggestedLength) return;
    similar_[bucket_key(name.size(), 0, name.front())].push_back(position);
    similar_[bucket_key(name.size(), 1, name.back())].push_back(position);
}

std::size_t Environment::name_count() const {
    if (!index_.empty()) return index_.size();
    std::size_t count = 0;
    for (const Binding& b : bindings_) count += find_local(b.name) == &b ? 1 : 0;
    return count;
}

void Environment::truncate(std::size_t size) {
    while (bindings_.size() > size) {
        std::string name = std::move(bindings_.back().name);
        bindings_.pop_back();
        if (index_.empty()) continue;
        index_.erase(name);
        if (!name.empty() && name.size() <= kMaxSuggestedLength)
            for (std::uint64_t key : {bucket_key(name.size(), 0, name.front()), bucket_key(name.size(), 1, name.back())}) {
                auto& bucket = similar_[key];
                while (!bucket.empty() && bucket.back() >= bindings_.size()) bucket.pop_back();
            }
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
    similar_.clear();
}

std::vector<std::string> Environment::suggestion_candidates(std::string_view name) const {
    std::vector<std::string> out;
    if (name.empty() || name.size() > kMaxSuggestedLength) return out;
    const std::size_t allowed = allowed_edits(name.size());
    for (const Environment* env = this; env; env = env->parent_.get()) {
        if (env->index_.empty()) {
            for (const Binding& b : env->bindings_) out.push_back(b.name);
            continue;
        }
        std::size_t shortest = name.size() > allowed ? name.size() - allowed : 1;
        for (std::size_t length = shortest; length <= name.size() + allowed; ++length)
            for (int end = 0; end < 2; ++end) {
                auto it = env->similar_.find(bucket_key(length, end, end == 0 ? name.front() : name.back()));
                if (it == env->similar_.end()) continue;
                const std::vector<std::size_t>& bucket = it->second;
                std::size_t taken = std::min(bucket.size(), kCandidatesPerBucket);
                for (std::size_t i = bucket.size() - taken; i < bucket.size(); ++i)
                    out.push_back(env->bindings_[bucket[i]].name);
            }
    }
    return out;
}

}  // namespace imp
