#pragma once
// Runtime values of imp. A Value is small and cheap to copy: large payloads
// (strings, vectors, functions, shapes) sit behind shared immutable storage.
//
//   nil       what print and assert return
//   number    a double
//   bool      true or false
//   string    text
//   vector    any number of values; a 3-vector of numbers is a point
//   function  a user closure (fn) or a builtin
//   field     a scalar field over x, y, z: a node of the run's expression graph
//   shape     an imp::Shape (field plus bounds), combined with | & -
//   profile   an imp::Profile: a 2D region of the xy plane (field/profiles.hpp);
//             not a solid until extruded or revolved

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "field/graph.hpp"
#include "field/profiles.hpp"
#include "field/shape.hpp"

namespace imp {

class Environment;
struct Builtin;
struct FnStmt;
class Value;
struct StringData;
struct VectorData;

struct Field {
    std::shared_ptr<Graph> graph;
    NodeId node = kNoNode;
};

// A function value: either a closure over the scope it was defined in, or a builtin.
struct Function {
    std::string name;
    const FnStmt* decl = nullptr;          // user function: its definition
    std::shared_ptr<Environment> scope;    // user function: where it was defined
    const Builtin* builtin = nullptr;      // builtin function
    bool is_builtin() const { return builtin != nullptr; }
};

enum class ValueType { Nil, Number, Bool, String, Vector, Function, Field, Shape, Profile };

// "number", "vector", ... as used in error messages.
std::string_view type_name(ValueType type);

class Value {
public:
    Value() = default;   // nil
    static Value number(double v);
    static Value boolean(bool v);
    static Value string(std::string v);
    static Value vector(std::vector<Value> items);
    static Value vec3(glm::dvec3 v);
    static Value function(std::shared_ptr<const Function> f);
    static Value field(Field f);
    static Value shape(Shape s);
    static Value profile(Profile p);

    ValueType type() const { return static_cast<ValueType>(data_.index()); }
    std::string_view type_name() const { return imp::type_name(type()); }
    bool is_nil() const { return type() == ValueType::Nil; }
    bool is_number() const { return type() == ValueType::Number; }
    bool is_bool() const { return type() == ValueType::Bool; }
    bool is_string() const { return type() == ValueType::String; }
    bool is_vector() const { return type() == ValueType::Vector; }
    bool is_function() const { return type() == ValueType::Function; }
    bool is_field() const { return type() == ValueType::Field; }
    bool is_shape() const { return type() == ValueType::Shape; }
    bool is_profile() const { return type() == ValueType::Profile; }

    // Accessors; each requires the matching type.
    double as_number() const { return std::get<double>(data_); }
    bool as_bool() const { return std::get<bool>(data_); }
    const std::string& as_string() const;
    const std::vector<Value>& as_vector() const;
    // How deeply vectors nest in this value: 0 for anything but a vector, 1 for a
    // vector of non-vectors.
    std::uint32_t vector_depth() const;
    const Function& as_function() const { return *std::get<FunctionPtr>(data_); }
    const std::shared_ptr<const Function>& function_ptr() const { return std::get<FunctionPtr>(data_); }
    const Field& as_field() const { return std::get<Field>(data_); }
    const Shape& as_shape() const { return *std::get<ShapePtr>(data_); }
    const Profile& as_profile() const { return *std::get<ProfilePtr>(data_); }

    // A 3-vector of numbers as a point, if this is one.
    std::optional<glm::dvec3> to_vec3() const;

private:
    using StringPtr = std::shared_ptr<const StringData>;
    using VectorPtr = std::shared_ptr<const VectorData>;
    using FunctionPtr = std::shared_ptr<const Function>;
    using ShapePtr = std::shared_ptr<const Shape>;
    using ProfilePtr = std::shared_ptr<const Profile>;
    // The order matches ValueType.
    std::variant<std::monostate, double, bool, StringPtr, VectorPtr, FunctionPtr, Field, ShapePtr, ProfilePtr> data_;
};

// The payloads of strings and vectors. Each counts its bytes against the memory budget
// (base/memory_budget.hpp) while it lives.
struct StringData {
    explicit StringData(std::string s);
    ~StringData();
    StringData(const StringData&) = delete;
    StringData& operator=(const StringData&) = delete;
    std::string text;
    std::size_t charged;
};

struct VectorData {
    explicit VectorData(std::vector<Value> v);   // throws LimitExceeded past kMaxVectorNesting
    ~VectorData();
    VectorData(const VectorData&) = delete;
    VectorData& operator=(const VectorData&) = delete;
    std::vector<Value> items;
    std::size_t charged;
    std::uint32_t depth;
};

inline const std::string& Value::as_string() const { return std::get<StringPtr>(data_)->text; }
inline const std::vector<Value>& Value::as_vector() const { return std::get<VectorPtr>(data_)->items; }
inline std::uint32_t Value::vector_depth() const {
    return is_vector() ? std::get<VectorPtr>(data_)->depth : 0;
}

// Numbers in shortest round-trip form: 14, 0.5, -0.25, 100000, 0.0001, 1e-05, 1e+20,
// inf, nan.
std::string format_number(double v);

// How a value prints on its own (print, imp eval): strings as their bare text, shapes
// as their summary, everything else as in format_value.
std::string display_value(const Value& v);
// How a value prints inside a vector: strings quoted, shapes as <summary>.
std::string format_value(const Value& v);
// One line: "sphere shape, 5 nodes, bounds [[-1, -1, -1], [1, 1, 1]]" or
// "union shape, 9 nodes, unbounded (x, -z)".
std::string shape_summary(const Shape& s);
// "circle profile, 5 nodes, bounds [[-1, -1], [1, 1]]".
std::string profile_summary(const Profile& p);

// Structural equality for plain data; fields and shapes are equal when they are the
// same graph node (hash-consing makes equal expressions the same node).
bool values_equal(const Value& a, const Value& b);

}  // namespace imp
