#pragma once
// An error whose message is ready to show to a user as it is, e.g. "cannot write
// 'out/x.glb': No such file or directory" or "unknown colormap `jett`": the colour and
// export stages throw it, and the commands print it.

#include <stdexcept>
#include <string>

namespace imp {

class UserError : public std::runtime_error {
public:
    explicit UserError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace imp
