#pragma once
// The one switch over ops that every evaluation shares. A domain is a class with a
// member function per op, named in ops.hpp's table, that writes op(a[, b]) into `out`;
// leaves call constant(out, c) and coordinate(out, axis). Scalar domains take values,
// lane domains take rows of many points at once; the switch is the same.

#include "field/ops.hpp"

namespace imp {

template <class Domain, class Out, class In>
[[gnu::always_inline]] inline void dispatch(Domain& domain, Op op, double constant, Out&& out, const In& a, const In& b) {
    switch (op) {
    case Op::Const: domain.constant(out, constant); break;
    case Op::X: domain.coordinate(out, 0); break;
    case Op::Y: domain.coordinate(out, 1); break;
    case Op::Z: domain.coordinate(out, 2); break;
#define IMP_DISPATCH_UNARY(Enumerator, name) \
    case Op::Enumerator: domain.name(out, a); break;
        IMP_UNARY_OPS(IMP_DISPATCH_UNARY)
#undef IMP_DISPATCH_UNARY
#define IMP_DISPATCH_BINARY(Enumerator, name) \
    case Op::Enumerator: domain.name(out, a, b); break;
        IMP_BINARY_OPS(IMP_DISPATCH_BINARY)
#undef IMP_DISPATCH_BINARY
    }
}

}  // namespace imp
