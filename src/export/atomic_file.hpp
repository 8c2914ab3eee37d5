#pragma once
// Writing a file atomically: the bytes go to a uniquely named temporary file in the
// target's directory, which then takes the target's name (swapped with an existing
// file, which is removed, or renamed). Readers see the old file or the whole new one,
// never a part; a failure, or SIGINT, SIGTERM or SIGHUP, removes the temporary and
// leaves an existing target untouched. (Not flushed to disk first: that only guards against the machine
// crashing, and waits for the disk, which is slow.)

#include <filesystem>
#include <functional>
#include <string_view>

namespace imp {

struct AtomicWriteOptions {
    bool replace_read_only = false;   // else a target without write permission is refused
};

// Receives the file's bytes piece by piece.
using ByteSink = std::function<void(std::string_view bytes)>;

// Throws UserError such as "cannot write 'out/x.glb': No such file or directory".
// An existing regular file's permissions carry over to the new one; a symbolic link
// at the target is replaced by the file, and what it pointed at is left alone.
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes,
                           const AtomicWriteOptions& options = {});

// As above, with the bytes produced by `produce` through the sink it is given. If
// `produce` throws, the temporary is removed and the exception goes on unchanged.
void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(const ByteSink&)>& produce,
                           const AtomicWriteOptions& options = {});

}  // namespace imp
