#pragma once
// What a point query returns when its answer may not exist: a value, or the reason
// there is none ("the gradient vanishes at (0, 0, 0)"). Queries never hand back NaN.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace imp {

// Raised for query arguments that are wrong in themselves (a step size of 0).
class QueryError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

template <class T>
class QueryResult {
public:
    static QueryResult defined(T value) { return QueryResult(std::move(value), {}); }
    static QueryResult undefined(std::string why) { return QueryResult(std::nullopt, std::move(why)); }

    bool has_value() const { return value_.has_value(); }
    explicit operator bool() const { return has_value(); }
    // The value; throws QueryError with the reason when there is none.
    const T& value() const {
        if (!value_) throw QueryError(why_);
        return *value_;
    }
    const T& operator*() const { return value(); }
    const T* operator->() const { return &value(); }
    const std::string& why() const { return why_; }

private:
    QueryResult(std::optional<T> v, std::string why) : value_(std::move(v)), why_(std::move(why)) {}
    std::optional<T> value_;
    std::string why_;
};

}  // namespace imp
