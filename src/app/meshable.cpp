#include "app/meshable.hpp"

#include "eval/builtin_registry.hpp"
#include "eval/shape_args.hpp"

namespace imp {

Meshable meshable(const Value& value) {
    if (value.is_shape()) return {value.as_shape(), {}};
    if (value.is_field()) {
        Shape s;
        s.graph = value.as_field().graph;
        s.node = value.as_field().node;
        s.kind = "field";
        return {s, {}};
    }
    if (value.is_profile()) return {std::nullopt, std::string("a profile, not a shape or a field; ") + kProfileIsNotASolid};
    return {std::nullopt, with_article(value.type_name()) + ", not a shape or a field"};
}

}  // namespace imp
