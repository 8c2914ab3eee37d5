#pragma once
// Test helper: a .glb's JSON chunk, parsed, and its BIN chunk's bytes.

#include <cstdint>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

namespace imp::test {

struct Glb {
    nlohmann::json json;
    std::string bin;
};

inline Glb split_glb(const std::string& bytes) {
    std::uint32_t json_length = 0, bin_length = 0;
    std::memcpy(&json_length, bytes.data() + 12, 4);
    std::memcpy(&bin_length, bytes.data() + 20 + json_length, 4);
    return {nlohmann::json::parse(bytes.substr(20, json_length)), bytes.substr(28 + json_length, bin_length)};
}

}  // namespace imp::test
