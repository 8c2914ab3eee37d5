// The interpreter's tape memo: a script's queries of one shape compile its tape once,
// and each interpreter keeps its own.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "eval/interpreter.hpp"

namespace imp {
namespace {

TEST(QueryMemo, RepeatedQueriesOfAShapeCompileItOnce) {
    std::ostringstream out;
    Interpreter interpreter(InterpreterOptions{.out = &out});
    const RunResult run = interpreter.run_source("<memo>",
                                                 "s = sphere(1) | box(1).move(2, 0, 0)\n"
                                                 "print(value(s, [0, 0, 0]))\n"
                                                 "print(grad(s, [1, 0, 0]))\n"
                                                 "print(normal(s, [0, 1, 0]))\n"
                                                 "print(curvature(s, [0, 0, 1]))\n"
                                                 "print(bounds(s))\n");
    ASSERT_TRUE(run.ok());
    EXPECT_EQ(out.str(), "-1\n[1, 0, 0]\n[0, 1, 0]\n1\n[[-1, -1, -1], [2.5, 1, 1]]\n");
    EXPECT_EQ(interpreter.tapes().size(), 1u);

    const RunResult more = interpreter.run_source("<more>", "print(value(sphere(2), [0, 0, 0]))\n"
                                                            "print(value(sphere(2), [1, 0, 0]))\n");
    ASSERT_TRUE(more.ok());
    EXPECT_EQ(interpreter.tapes().size(), 2u);

    Interpreter other;
    EXPECT_EQ(other.tapes().size(), 0u);
}

}  // namespace
}  // namespace imp
