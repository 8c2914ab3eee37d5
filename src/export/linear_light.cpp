#include "export/linear_light.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "export/colormap.hpp"

namespace imp {

namespace {

// srgb_to_linear's pow((c + 0.055) / 1.055, 2.4) for c in (0.04045, 1], where x lies in
// (0.09, 1]. With x = 2^e m, m in [1, 2), and m = m_i (1 + r) for m_i = 1 + i/1024:
//   x^a = (2^e)^a  m_i^a  (1 + r)^a,   0 <= r < 1/1024,
// the first two from tables made with std::pow, the last a binomial series to r^4
// (the next term is below 1e-17). That is within about ten ulps of the double pow, and
// wherever those could round to another float, the double pow decides.
constexpr double kExponent = 2.4;   // the double srgb_to_linear raises to
constexpr int kTableBits = 10;
constexpr std::size_t kTableSize = std::size_t{1} << kTableBits;
constexpr int kTerms = 4;

struct PowerTables {
    std::array<double, 5> binade{};           // (2^-k)^a, for e = -k
    std::array<double, kTableSize> power{};   // m_i^a
    std::array<double, kTableSize> inverse{}; // 1 / m_i
    std::array<double, kTerms + 1> series{};  // binomial(a, k)
};

PowerTables make_power_tables() {
    PowerTables t;
    for (std::size_t k = 0; k < t.binade.size(); ++k) {
        t.binade[k] = std::pow(std::ldexp(1.0, -static_cast<int>(k)), kExponent);
    }
    for (std::size_t i = 0; i < kTableSize; ++i) {
        const double m_i = 1.0 + static_cast<double>(i) / kTableSize;
        t.power[i] = std::pow(m_i, kExponent);
        t.inverse[i] = 1.0 / m_i;
    }
    t.series[0] = 1.0;
    for (int k = 1; k <= kTerms; ++k) t.series[k] = t.series[k - 1] * (kExponent - (k - 1)) / k;
    return t;
}

const PowerTables kTables = make_power_tables();

// x^a for x in (0.09, 1], to a few ulps.
double power_near(double x) {
    constexpr int kBelowIndex = 52 - kTableBits;   // the mantissa bits below m_i's
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const auto binade = static_cast<std::size_t>(1023 - static_cast<int>(bits >> 52));   // -e: 0 .. 4
    const std::uint64_t m_bits = (bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull;
    const double m = std::bit_cast<double>(m_bits);
    const double m_i = std::bit_cast<double>(m_bits & ~((std::uint64_t{1} << kBelowIndex) - 1));
    const auto i = static_cast<std::size_t>((m_bits >> kBelowIndex) & (kTableSize - 1));
    const double r = (m - m_i) * kTables.inverse[i];   // m - m_i is exact
    const auto& c = kTables.series;
    const double r2 = r * r;
    const double series = (c[0] + r * c[1]) + r2 * ((c[2] + r * c[3]) + r2 * c[4]);
    return kTables.binade[binade] * kTables.power[i] * series;
}

// Whether y, a positive double in float's normal range, lies so near a point halfway
// between two floats that a value within `margin` (relative) of it could round to
// another float than y does.
bool near_a_rounding_boundary(double y, double margin) {
    const float f = static_cast<float>(y);
    const auto bits = std::bit_cast<std::uint32_t>(f);
    const double below = (static_cast<double>(f) + std::bit_cast<float>(bits - 1)) * 0.5;   // exact
    const double above = (static_cast<double>(f) + std::bit_cast<float>(bits + 1)) * 0.5;
    return y - below <= margin * y || above - y <= margin * y;
}

// The power for c in (0.04045, 1].
float power_part(float c) {
    const double d = c;
    // Within two ulps of the x srgb_to_linear divides out, which moves x^a by under five.
    const double y = power_near((d + 0.055) * (1.0 / 1.055));
    // 2^-40 is hundreds of times the worst difference from std::pow (about ten ulps).
    return near_a_rounding_boundary(y, 0x1p-40) ? static_cast<float>(srgb_to_linear(d)) : static_cast<float>(y);
}

// Each thread remembers the components it converted last, by their bits, in 128 KiB: a
// mesh's colours repeat (flat faces, spheres, cylinders, values beyond the range), and
// a look-up is a few times cheaper than the power. 0 (the bits of +0, never in the
// power's range) marks an empty slot, so the zeroed memory a thread starts with is empty.
struct Remembered {
    std::uint32_t bits;
    float linear;
};
constexpr int kRememberedBits = 14;
thread_local std::array<Remembered, std::size_t{1} << kRememberedBits> remembered;

}  // namespace

float srgb_to_linear_float(float c) {
    const double d = c;
    // The power's range; elsewhere (the linear part, clamping, NaN) srgb_to_linear is cheap.
    if (!(d > 0.04045 && d <= 1.0)) return static_cast<float>(srgb_to_linear(d));
    const auto bits = std::bit_cast<std::uint32_t>(c);
    Remembered& slot = remembered[(bits * 0x9e3779b1u) >> (32 - kRememberedBits)];
    if (slot.bits != bits) slot = {bits, power_part(c)};
    return slot.linear;
}

glm::vec3 linear_light(glm::vec3 srgb) {
    return {srgb_to_linear_float(srgb.r), srgb_to_linear_float(srgb.g), srgb_to_linear_float(srgb.b)};
}

}  // namespace imp
