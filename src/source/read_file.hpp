#pragma once
// Reading a script from disk or standard input, with errors as plain sentences.

#include <optional>
#include <string>

namespace imp {

struct FileContents {
    std::optional<std::string> text;   // empty when reading failed
    std::string error;                 // why, e.g. "no such file or directory"
};

// Reads a whole file; the path "-" means standard input.
FileContents read_source_file(const std::string& path);

}  // namespace imp
