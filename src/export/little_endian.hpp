#pragma once
// Appending binary numbers in little-endian order, whatever the host's order (STL and
// PLY files and the GLB container are little-endian).

#include <bit>
#include <cstdint>

namespace imp {

// `Bytes` is a std::basic_string of char (std::string, EncodedBytes).
template <class Bytes>
void put_u8(Bytes& out, std::uint8_t v) {
    out.push_back(static_cast<char>(v));
}

template <class Bytes>
void put_u16(Bytes& out, std::uint16_t v) {
    put_u8(out, static_cast<std::uint8_t>(v & 0xffu));
    put_u8(out, static_cast<std::uint8_t>(v >> 8));
}

template <class Bytes>
void put_u32(Bytes& out, std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) put_u8(out, static_cast<std::uint8_t>((v >> shift) & 0xffu));
}

template <class Bytes>
void put_f32(Bytes& out, float v) {
    put_u32(out, std::bit_cast<std::uint32_t>(v));
}

}  // namespace imp
