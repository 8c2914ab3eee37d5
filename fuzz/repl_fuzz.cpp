// Fuzz target: the REPL's line handling without a terminal. The bytes are the lines
// typed; a line that is a lone 0x03 byte is Ctrl-C. Each line is also completed as
// Tab would complete it. :load is pointed at a file that does not exist (reading
// whatever path the fuzzer writes could block), and :mesh parses its words but writes
// nothing.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/limits.hpp"
#include "fuzz/script_shape.hpp"
#include "repl/commands.hpp"
#include "repl/repl.hpp"
#include "repl/words.hpp"

namespace {

bool is_load(std::string_view line) {
    line = imp::trim(line);
    if (!line.starts_with(':')) return false;
    auto [word, rest] = imp::split_first_word(line);
    const imp::Command* command = imp::find_command(word.substr(1)).command;
    return command && command->id == imp::CommandId::Load;
}

class FuzzedLines final : public imp::LineReader {
public:
    FuzzedLines(std::string_view text, imp::Repl& repl) : text_(text), repl_(repl) {}

    imp::ReadResult read_line(std::string_view) override {
        if (pos_ >= text_.size()) return {imp::ReadStatus::EndOfInput, ""};
        std::size_t end = text_.find('\n', pos_);
        if (end == std::string_view::npos) end = text_.size();
        std::string line(text_.substr(pos_, end - pos_));
        pos_ = end + 1;
        if (line == "\x03") return {imp::ReadStatus::Interrupted, ""};
        (void)repl_.complete(line);
        if (is_load(line)) line = std::string(":load ") + imp::fuzz::kNoFolder + "/script.imp";
        return {imp::ReadStatus::Line, line};
    }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    imp::Repl& repl_;
};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    imp::fuzz::set_fuzzing_limits();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    imp::fuzz::NullStream out;
    imp::fuzz::NullStream err;
    imp::ReplOptions options;
    options.out = &out;
    options.err = &err;
    options.mesh = [](const imp::Shape&, const std::vector<std::string>&, std::ostream&, std::ostream&) {
        return 0;
    };
    imp::Repl repl(options);
    FuzzedLines lines(std::string_view(reinterpret_cast<const char*>(data), size), repl);
    (void)repl.run(lines);
    return 0;
}
