#pragma once
// Where the REPL's lines come from. Two kinds of reader share this interface: an
// editing one for terminals (libedit: prompts, history, Tab completion) and a plain
// one for pipes and files (no prompt, no editing). The REPL loop itself does not
// know which it has.

#include <string>
#include <string_view>

namespace imp {

enum class ReadStatus {
    Line,          // a line was read (without its line break)
    Interrupted,   // Ctrl-C: abandon the input being typed
    EndOfInput,    // Ctrl-D on an empty line, or the end of the stream
};

struct ReadResult {
    ReadStatus status = ReadStatus::EndOfInput;
    std::string text;
};

class LineReader {
public:
    virtual ~LineReader() = default;
    // Reads one line, showing `prompt` first where the reader shows prompts.
    virtual ReadResult read_line(std::string_view prompt) = 0;
    // A finished input (possibly several lines joined), for history recall.
    virtual void remember(std::string_view entry) { (void)entry; }
    // Whether a person is typing: the REPL then prints a greeting and prompts.
    virtual bool interactive() const { return false; }
};

}  // namespace imp
