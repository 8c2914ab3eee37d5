// `imp check` on scripts whose every line fails: each error's "did you mean" must cost
// the same however many names came before, so the time per line stays flat.

#include <benchmark/benchmark.h>

#include <sstream>
#include <string>

#include "eval/interpreter.hpp"

namespace {

std::string failing_lines(int count) {
    std::string text;
    for (int i = 0; i < count; ++i) text += "a" + std::to_string(i) + " = b" + std::to_string(i) + "\n";
    return text;
}

void BM_CheckUnknownNames(benchmark::State& state) {
    const std::string text = failing_lines(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        std::ostringstream out;
        imp::InterpreterOptions options;
        options.out = &out;
        imp::Interpreter interpreter(options);
        imp::RunResult result = interpreter.run_source("check.imp", text, imp::ErrorMode::KeepGoing);
        benchmark::DoNotOptimize(result.errors.size());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CheckUnknownNames)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
