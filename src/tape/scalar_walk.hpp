#pragma once
// The tape walk over a scalar domain (one value per slot, in `slots`), shared by the
// scalar evaluators: each op of `arithmetic` writes its slot; returns the result slot.

#include <cstdint>
#include <vector>

#include "field/scalar_domain.hpp"
#include "tape/tape.hpp"
#include "tape/walk.hpp"

namespace imp {

template <class Arithmetic>
typename Arithmetic::Value walk_scalar(const Tape& tape, std::vector<typename Arithmetic::Value>& slots,
                                       const Arithmetic& arithmetic) {
    ScalarDomain<Arithmetic> domain{arithmetic};
    auto* const s = slots.data();
    walk(tape, domain, [s](std::uint32_t slot) -> auto& { return s[slot]; });
    return s[tape.result_slot()];
}

}  // namespace imp
