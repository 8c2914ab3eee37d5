#pragma once
// The interpreter's limits for fuzzing. Under the sanitizers a script that runs the
// whole default step budget (a second in a normal build) takes over 20 s, libFuzzer's
// timeout; a smaller budget still stops every runaway recursion, quickly.

#include "eval/interpreter.hpp"

namespace imp::fuzz {

inline void set_fuzzing_limits() {
    default_eval_limits().max_steps = 300000;
    default_eval_limits().max_memory = 512u << 20;
}

}  // namespace imp::fuzz
