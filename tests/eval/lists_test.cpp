// Lists: range, comprehensions, `++`, indexing from the end, and the builtins that
// go over vectors (map, filter, sum, min, max, union, intersection).

#include <gtest/gtest.h>

#include <algorithm>

#include "eval_helpers.hpp"

namespace imp {
namespace {

using testing::eval;
using testing::run;

TEST(Range, CountsUpToButNotIncludingTheEnd) {
    EXPECT_EQ(eval("range(5)"), "[0, 1, 2, 3, 4]");
    EXPECT_EQ(eval("range(2, 5)"), "[2, 3, 4]");
    EXPECT_EQ(eval("range(2, 10, 3)"), "[2, 5, 8]");
    EXPECT_EQ(eval("range(5, 0, -2)"), "[5, 3, 1]");
    EXPECT_EQ(eval("range(0, 1, 0.25)"), "[0, 0.25, 0.5, 0.75]");
    EXPECT_EQ(eval("range(0)"), "[]");
    EXPECT_EQ(eval("range(-3)"), "[]");
    EXPECT_EQ(eval("range(3, 1)"), "[]");
    EXPECT_EQ(eval("range(2.5)"), "[0, 1, 2]");
    EXPECT_EQ(eval("range(0, 10, step: 5)"), "[0, 5]");
    // Items are start + i * step: ten of them, the last short of 1.
    EXPECT_EQ(eval("len(range(0, 1, 0.1))"), "10");
    EXPECT_EQ(eval("range(0, 1, 0.1)[-1]"), "0.9");
    EXPECT_EQ(eval("len(range(0, 0.3, 0.1))"), "3");
}

TEST(Range, Errors) {
    EXPECT_EQ(eval("range(1, 2, 0)"), "error: `range` needs a step other than 0");
    EXPECT_EQ(eval("range(1 / 0)"), "error: `range` needs finite numbers, got inf for `a`");
    EXPECT_EQ(eval("range(0, 0 / 0)"), "error: `range` needs finite numbers, got nan for `b`");
    EXPECT_EQ(eval("range(\"3\")"), "error: `range` expects a number for `a`, got string");
}

TEST(Range, AHugeRangeStopsAtTheMemoryBudget) {
    for (const char* text : {"range(1e12)", "range(1e300)", "range(-1e300, 1e300)", "range(0, 1, 1e-300)"}) {
        std::string r = eval(text);
        EXPECT_EQ(r.rfind("error: out of memory budget: the script holds ", 0), 0u) << text << ": " << r;
    }
}

TEST(Comprehensions, MakeVectors) {
    EXPECT_EQ(eval("[i * i for i in range(5)]"), "[0, 1, 4, 9, 16]");
    EXPECT_EQ(eval("[i for i in range(10) if i % 3 == 0]"), "[0, 3, 6, 9]");
    EXPECT_EQ(eval("[[i, j] for i in range(3) for j in range(i)]"), "[[1, 0], [2, 0], [2, 1]]");
    EXPECT_EQ(eval("[[i, j] for i in range(3) if i > 0 for j in range(2) if j != i]"), "[[1, 0], [2, 0], [2, 1]]");
    EXPECT_EQ(eval("[s ++ \"!\" for s in [\"a\", \"b\"]]"), "[\"a!\", \"b!\"]");
    EXPECT_EQ(eval("[p * 2 for p in [[1, 0, 0], [0, 1, 0]]]"), "[[2, 0, 0], [0, 2, 0]]");
    EXPECT_EQ(eval("[i for i in []]"), "[]");
    EXPECT_EQ(eval("[1 for i in range(3) if false]"), "[]");
}

TEST(Comprehensions, LoopVariablesAreLocal) {
    // The loop variable is not visible after the comprehension, and a later clause
    // sees the earlier ones.
    EXPECT_EQ(run("v = [i for i in range(3)]\ni"), "error: unknown name `i`");
    EXPECT_EQ(run("n = 10\n[n + i for i in range(2)]"), "[10, 11]");
    EXPECT_EQ(run("fn f(k) = [k * i for i in range(3)]\nf(2)"), "[0, 2, 4]");
    EXPECT_EQ(run("[[j for j in range(i)] for i in range(3)]"), "[[], [0], [0, 1]]");
}

TEST(Comprehensions, Errors) {
    EXPECT_EQ(eval("[i for i in 5]"),
              "error: `for` goes over the items of a vector, got a number; for the numbers 0 to n - 1 write range(n)");
    EXPECT_EQ(eval("[i for i in \"abc\"]"), "error: `for` goes over the items of a vector, got a string");
    EXPECT_EQ(eval("[i for i in [1] if 1]"), "error: the condition of `if` in a comprehension must be a bool, got number");
    EXPECT_EQ(eval("[1 / \"a\" for i in [1]]"),
              "error: `/` needs numbers or fields, or a vector divided by a number, got number and string");
}

TEST(Comprehensions, AHugeOneStopsAtTheStepBudget) {
    std::ostringstream out;
    InterpreterOptions options{&out};
    options.max_steps = 100000;
    Interpreter in(options);
    RunResult r = in.run_source("t.imp", "v = [[i, j] for i in range(1000) for j in range(1000)]");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.errors[0].message, "evaluation stopped after 100000 steps: a comprehension may have too many "
                                   "items, or the script may loop for ever through recursion (raise the limit with "
                                   "--max-steps or IMP_MAX_STEPS)");
}

TEST(Comprehensions, AHugeOneStopsAtTheMemoryBudget) {
    std::ostringstream out;
    InterpreterOptions options{&out};
    options.max_memory = 10000000;
    Interpreter in(options);
    RunResult r = in.run_source("t.imp", "v = [i for i in range(200000)]\nw = [i for i in v]");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.errors[0].message.rfind("out of memory budget: the script holds ", 0), 0u) << r.errors[0].message;
    EXPECT_EQ(r.errors[0].span.begin, 4u);   // the first comprehension, as it grows
}

TEST(Concatenation, JoinsVectorsAndStrings) {
    EXPECT_EQ(eval("[1, 2] ++ [3]"), "[1, 2, 3]");
    EXPECT_EQ(eval("[] ++ []"), "[]");
    EXPECT_EQ(eval("[\"a\"] ++ [[1, 2]] ++ [true]"), "[\"a\", [1, 2], true]");
    EXPECT_EQ(eval("\"ab\" ++ \"cd\""), "abcd");
    // `+` on vectors still adds item by item: points stay points.
    EXPECT_EQ(eval("[1, 2, 3] + [10, 20, 30]"), "[11, 22, 33]");
    EXPECT_EQ(eval("[1] ++ 2"), "error: `++` joins two vectors or two strings, got vector and number; to add one item "
                                "write `xs ++ [item]`");
    EXPECT_EQ(eval("2 ++ [1]"), "error: `++` joins two vectors or two strings, got number and vector; to add one item "
                                "write `[item] ++ xs`");
    EXPECT_EQ(eval("\"a\" ++ 1"), "error: `++` joins two vectors or two strings, got string and number");
}

TEST(Indexing, NegativeIndicesCountFromTheEnd) {
    EXPECT_EQ(eval("[10, 20, 30][-1]"), "30");
    EXPECT_EQ(eval("[10, 20, 30][-3]"), "10");
    EXPECT_EQ(eval("[10, 20, 30][-4]"),
              "error: index -4 is out of range for a vector of length 3 (-1 is the last item, -3 the first)");
    EXPECT_EQ(eval("range(4)[-2]"), "2");
}

TEST(ListBuiltins, MapAndFilter) {
    EXPECT_EQ(run("fn sq(v) = v * v\nmap(sq, range(4))"), "[0, 1, 4, 9]");
    EXPECT_EQ(run("fn sq(v) = v * v\nrange(4).map(sq)"), "[0, 1, 4, 9]");
    EXPECT_EQ(eval("map(sqrt, [1, 4, 9])"), "[1, 2, 3]");
    EXPECT_EQ(eval("map(len, [[1], \"ab\", []])"), "[1, 2, 0]");
    EXPECT_EQ(run("fn even(n) = n % 2 == 0\nfilter(even, range(7))"), "[0, 2, 4, 6]");
    EXPECT_EQ(run("fn even(n) = n % 2 == 0\nrange(7).filter(even)"), "[0, 2, 4, 6]");
    EXPECT_EQ(eval("map(1, [2])"), "error: `map` expects a function for `f`, got number");
    EXPECT_EQ(eval("map(sqrt, 2)"), "error: `map` expects a vector for `xs`, got number");
    EXPECT_EQ(eval("filter(sqrt, [4])"),
              "error: `filter` needs a function that returns a bool, but it returned a number for item 0");
    EXPECT_EQ(run("fn add(a, b) = a + b\nmap(add, [1])"), "error: `add` needs an argument for `b`");
}

TEST(ListBuiltins, Sum) {
    EXPECT_EQ(eval("sum([1, 2, 3.5])"), "6.5");
    EXPECT_EQ(eval("sum([])"), "0");
    EXPECT_EQ(eval("sum([[1, 0, 0], [0, 2, 0], [0, 0, 3]])"), "[1, 2, 3]");
    EXPECT_EQ(eval("sum(range(101))"), "5050");
    EXPECT_EQ(eval("sum([x, 1])"), "<field, 3 nodes>");
    EXPECT_EQ(eval("sum([1, [2]])"),
              "error: `sum` adds numbers, fields or vectors, all of one kind, but item 1 is a vector and item 0 a number");
    EXPECT_EQ(eval("sum([sphere(1)])"), "error: `sum` adds numbers, fields or vectors, all of one kind, but item 0 is a "
                                        "shape; for the union of shapes write union(xs)");
    EXPECT_EQ(eval("sum(3)"), "error: `sum` expects a vector for `xs`, got number");
}

TEST(ListBuiltins, MinAndMaxOfAList) {
    EXPECT_EQ(eval("min([i * i - 4 * i for i in range(6)])"), "-4");
    EXPECT_EQ(eval("max(range(10))"), "9");
    EXPECT_EQ(eval("min([])"), "error: `min` needs at least one value, and the vector is empty");
    EXPECT_EQ(eval("max([1, \"a\"])"), "error: `max` expects numbers or fields, got string (item 1 of the vector)");
}

TEST(ListBuiltins, UnionAndIntersectionOfAComprehension) {
    EXPECT_EQ(eval("union([sphere(1).move(3, 0, 0).rotate_z(i * 90) for i in range(4)])"),
              "union shape, 39 nodes, bounds [[-4, -4, -1], [4, 4, 1]]");
    EXPECT_EQ(eval("value(intersection([box(2).move(i * 0.5, 0, 0) for i in range(3)]), [0.75, 0, 0])"), "-0.25");
    EXPECT_EQ(eval("union([])"), "error: `union` needs at least one shape, and the vector is empty");
    EXPECT_EQ(eval("union([sphere(1), 2])"), "error: `union` expects shapes, got number (item 1 of the vector)");
}

// How many min nodes lie on the longest path down from `id`.
std::size_t min_depth(const Graph& g, NodeId id) {
    const Node& n = g.node(id);
    if (n.op != Op::Min) return 0;
    return 1 + std::max(min_depth(g, n.a), min_depth(g, n.b));
}

TEST(ListBuiltins, AUnionOfManyShapesIsABalancedTree) {
    std::ostringstream out;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", "union([sphere(0.5).move(i, 0, 0) for i in range(1024)])");
    ASSERT_TRUE(r.ok());
    const Shape& s = r.value->as_shape();
    EXPECT_EQ(min_depth(*s.graph, s.node), 10u);
    EXPECT_EQ(display_value(*r.value).substr(0, 22), "union shape, 8195 node");
}

}  // namespace
}  // namespace imp
