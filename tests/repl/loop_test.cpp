// The read loop with a scripted reader: prompts, Ctrl-C, end of input and what is
// kept in history, without a terminal.

#include <gtest/gtest.h>

#include <sstream>

#include "repl/repl.hpp"

namespace imp {
namespace {

// Hands out prepared results and records the prompts it was asked with and what the
// REPL asked it to remember.
class ScriptedReader final : public LineReader {
public:
    explicit ScriptedReader(std::vector<ReadResult> results) : results_(std::move(results)) {}
    ReadResult read_line(std::string_view prompt) override {
        prompts.emplace_back(prompt);
        if (next_ >= results_.size()) return {ReadStatus::EndOfInput, ""};
        return results_[next_++];
    }
    void remember(std::string_view entry) override { remembered.emplace_back(entry); }
    bool interactive() const override { return true; }

    std::vector<std::string> prompts;
    std::vector<std::string> remembered;

private:
    std::vector<ReadResult> results_;
    std::size_t next_ = 0;
};

ReadResult line(std::string text) { return {ReadStatus::Line, std::move(text)}; }
ReadResult interrupt() { return {ReadStatus::Interrupted, ""}; }

struct Loop {
    std::ostringstream out, err;
    std::unique_ptr<Repl> repl;
    Loop() {
        ReplOptions options;
        options.out = &out;
        options.err = &err;
        options.greeting = "hello";
        repl = std::make_unique<Repl>(options);
    }
};

TEST(ReplLoop, PromptsAndGreeting) {
    Loop loop;
    ScriptedReader reader({line("[1,"), line("2]"), line("3")});
    EXPECT_EQ(loop.repl->run(reader), 0);
    EXPECT_EQ(loop.out.str(), "hello\n[1, 2]\n3\n");
    EXPECT_EQ(reader.prompts, (std::vector<std::string>{"imp> ", "...> ", "imp> ", "imp> "}));
    EXPECT_EQ(reader.remembered, (std::vector<std::string>{"[1, 2]", "3"}));
}

TEST(ReplLoop, InterruptAbandonsTheWholeInput) {
    Loop loop;
    ScriptedReader reader({line("a = [1,"), line("2,"), interrupt(), line("a"), line("b = 5"), interrupt(), line("b")});
    loop.repl->run(reader);
    // `a` was never bound: the interrupted input did not run.
    EXPECT_EQ(loop.out.str(), "hello\n5\n");
    EXPECT_NE(loop.err.str().find("unknown name `a`"), std::string::npos) << loop.err.str();
    EXPECT_EQ(reader.prompts[3], "imp> ");   // back at the main prompt after Ctrl-C
    EXPECT_EQ(reader.remembered, (std::vector<std::string>{"a", "b = 5", "b"}));
}

TEST(ReplLoop, CommandsAreRememberedAndQuitEnds) {
    Loop loop;
    ScriptedReader reader({line("  :ast 1  "), line(":quit"), line("1")});
    EXPECT_EQ(loop.repl->run(reader), 0);
    EXPECT_EQ(loop.out.str(), "hello\n1\n");
    EXPECT_EQ(reader.remembered, (std::vector<std::string>{":ast 1", ":quit"}));
}

TEST(ReplLoop, ColonInsideAContinuationIsNotACommand) {
    Loop loop;
    ScriptedReader reader({line("[1,"), line(":list]")});
    loop.repl->run(reader);
    EXPECT_EQ(loop.out.str(), "hello\n");
    EXPECT_NE(loop.err.str().find("error:"), std::string::npos);
    EXPECT_EQ(loop.err.str().find("no bindings"), std::string::npos);
}

}  // namespace
}  // namespace imp
