#pragma once
// Lines from a stream, with no prompt and no editing: what the REPL reads when its
// input is a pipe or a file, so that `printf '...' | imp repl` behaves like a script.

#include <istream>

#include "repl/line_reader.hpp"

namespace imp {

class StreamLineReader final : public LineReader {
public:
    explicit StreamLineReader(std::istream& in) : in_(in) {}
    ReadResult read_line(std::string_view prompt) override;

private:
    std::istream& in_;
};

}  // namespace imp
