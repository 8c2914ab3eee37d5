#include "repl/stream_line_reader.hpp"

#include <string>

namespace imp {

ReadResult StreamLineReader::read_line(std::string_view /*prompt*/) {
    ReadResult result;
    if (!std::getline(in_, result.text)) {
        result.status = ReadStatus::EndOfInput;
        result.text.clear();
        return result;
    }
    // Files written on Windows end their lines with \r\n.
    if (!result.text.empty() && result.text.back() == '\r') result.text.pop_back();
    result.status = ReadStatus::Line;
    return result;
}

}  // namespace imp
