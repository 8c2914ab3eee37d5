#pragma once
// Appending binary numbers in little-endian order, whatever the host's order (STL and
// PLY files and the GLB container are little-endian).

#include <bit>
#include <cstdint>
#include <string>

namespace imp {

inline void put_u8(std::string& out, std::uint8_t v) { out.push_back(static_cast<char>(v)); }

inline void put_u16(std::string& out, std::uint16_t v) {
    put_u8(out, static_cast<std::uint8_t>(v & 0xffu));
    put_u8(out, static_cast<std::uint8_t>(v >> 8));
}

inline void put_u32(std::string& out, std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) put_u8(out, static_cast<std::uint8_t>((v >> shift) & 0xffu));
}

inline void put_f32(std::string& out, float v) { put_u32(out, std::bit_cast<std::uint32_t>(v)); }

}  // namespace imp
