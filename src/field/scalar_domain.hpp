#pragma once
// A domain for op_dispatch.hpp built from an arithmetic whose ops return values
// (Arithmetic::sin(a) and so on, as real_arithmetic.hpp writes them): each op stores
// its result in the output slot. An arithmetic may define settle(v), applied to every
// result, leaves included (intervals use it to turn NaN bounds into "anything").

#include "field/ops.hpp"

namespace imp {

template <class Arithmetic>
struct ScalarDomain {
    using Value = typename Arithmetic::Value;

    Arithmetic arithmetic;

    void constant(Value& out, double c) { store(out, arithmetic.constant(c)); }
    void coordinate(Value& out, int axis) { store(out, arithmetic.coordinate(axis)); }

#define IMP_SCALAR_UNARY(Enumerator, name) \
    void name(Value& out, const Value& a) { store(out, arithmetic.name(a)); }
    IMP_UNARY_OPS(IMP_SCALAR_UNARY)
#undef IMP_SCALAR_UNARY
#define IMP_SCALAR_BINARY(Enumerator, name) \
    void name(Value& out, const Value& a, const Value& b) { store(out, arithmetic.name(a, b)); }
    IMP_BINARY_OPS(IMP_SCALAR_BINARY)
#undef IMP_SCALAR_BINARY

private:
    void store(Value& out, const Value& result) {
        if constexpr (requires { arithmetic.settle(result); })
            out = arithmetic.settle(result);
        else
            out = result;
    }
};

}  // namespace imp
