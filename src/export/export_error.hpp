#pragma once
// The one error type of the export stage: its message is ready to show to a user,
// e.g. "cannot write 'out/x.glb': No such file or directory".

#include <stdexcept>
#include <string>

namespace imp {

class ExportError : public std::runtime_error {
public:
    explicit ExportError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace imp
