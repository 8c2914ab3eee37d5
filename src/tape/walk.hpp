#pragma once
// The tape walk, written once for every evaluator: each instruction dispatches its op
// to the domain (op_dispatch.hpp) with the slots it reads and writes. `slot(s)` gives
// slot s in the domain's own form: a reference to a value for scalar domains, the rows
// of a batch of points for lane domains. Operands never share the output's slot
// (tape.hpp), so an op may write while it reads.
//
// Always inlined, with the dispatch: an evaluator compiled for AVX2 (target_clones.hpp)
// then compiles its domain's lane loops for AVX2 too.

#include <cstdint>

#include "field/op_dispatch.hpp"
#include "tape/tape.hpp"

namespace imp {

template <class Domain, class Slot>
[[gnu::always_inline]] inline void walk(const Tape& tape, Domain& domain, Slot slot) {
    for (const Instruction& in : tape.instructions())
        dispatch(domain, in.op, in.constant, slot(in.out), slot(in.a), slot(in.b));
}

}  // namespace imp
