#pragma once
// Reading a script from disk or standard input, with errors as plain sentences.

#include <cstddef>
#include <optional>
#include <string>

namespace imp {

struct FileContents {
    std::optional<std::string> text;   // empty when reading failed
    std::string error;                 // why, e.g. "no such file or directory"
};

// Reads a whole file; the path "-" means standard input.
FileContents read_source_file(const std::string& path);

// Reads a file only if it is a regular one of at most `max_bytes`: a device, FIFO,
// socket or folder is refused without reading (or waiting on) it.
FileContents read_regular_file(const std::string& path, std::size_t max_bytes);

}  // namespace imp
