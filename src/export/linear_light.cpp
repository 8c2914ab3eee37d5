#include "export/linear_light.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>

#include <immintrin.h>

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

// 2^-40 is hundreds of times the worst difference of power_near from std::pow (about
// ten ulps).
constexpr double kPowerMargin = 0x1p-40;

// The power for d in (0.04045, 1] from the tables, as a float, and whether that is the
// answer: false near a rounding boundary, where the double pow must decide.
struct TabledPower {
    float value;
    bool settled;
};
TabledPower tabled_power(double d) {
    // Within two ulps of the x srgb_to_linear divides out, which moves x^a by under five.
    const double y = power_near((d + 0.055) * (1.0 / 1.055));
    return {static_cast<float>(y), !near_a_rounding_boundary(y, kPowerMargin)};
}

// The power for c in (0.04045, 1].
float power_part(float c) {
    const TabledPower p = tabled_power(c);
    return p.settled ? p.value : static_cast<float>(srgb_to_linear(static_cast<double>(c)));
}

// Each thread remembers the components it converted last, by their bits, in 128 KiB: a
// mesh's colours repeat (flat faces, spheres, cylinders, values beyond the range), and
// a look-up is a few times cheaper than the power. 0 (the bits of +0, never in the
// power's range) marks an empty slot, so freshly zeroed memory is empty. The table is
// allocated by the first conversion on a thread: as a thread_local array it was static
// TLS, which every thread of the process (TBB's workers too) zeroed when it started.
struct Remembered {
    std::uint32_t bits;
    float linear;
};
constexpr int kRememberedBits = 14;
using RememberedTable = std::array<Remembered, std::size_t{1} << kRememberedBits>;
thread_local std::unique_ptr<RememberedTable> remembered;

RememberedTable& remembered_table() {
    if (!remembered) remembered = std::make_unique<RememberedTable>();   // value-initialised: all empty
    return *remembered;
}

}  // namespace

float srgb_to_linear_float(float c) {
    const double d = c;
    // The power's range; elsewhere (the linear part, clamping, NaN) srgb_to_linear is cheap.
    if (!(d > 0.04045 && d <= 1.0)) return static_cast<float>(srgb_to_linear(d));
    const auto bits = std::bit_cast<std::uint32_t>(c);
    Remembered& slot = remembered_table()[(bits * 0x9e3779b1u) >> (32 - kRememberedBits)];
    if (slot.bits != bits) slot = {bits, power_part(c)};
    return slot.linear;
}

namespace {

// The first pass of srgb_to_linear_floats over in[0, m): power[k] is power_part's float
// for in[k], and settled[k] says whether that is the answer (in[k] in the power's range
// and clear of a rounding boundary). One by one, as power_part does it.
void powers_portable(const float* in, float* power, std::uint8_t* settled, std::size_t m) {
    for (std::size_t k = 0; k < m; ++k) {
        const double d = in[k];
        const TabledPower p = d > 0.04045 && d <= 1.0 ? tabled_power(d) : TabledPower{0.0f, false};
        power[k] = p.value;
        settled[k] = p.settled;
    }
}

// The same four lanes at a time, in AVX2: the same operations in the same order (no
// fused multiply-add), so the same bits; lanes outside the range compute the power of
// 0.5, unused. GCC does not vectorise power_near's table look-ups by itself (it will
// not gather), hence the intrinsics.
[[gnu::target("avx2")]] void powers_avx2(const float* in, float* power, std::uint8_t* settled, std::size_t m) {
    const __m256d lowest = _mm256_set1_pd(0.04045), one = _mm256_set1_pd(1.0), half = _mm256_set1_pd(0.5);
    const __m256i mantissa = _mm256_set1_epi64x(0x000fffffffffffffll);
    const __m256i exponent_zero = _mm256_set1_epi64x(0x3ff0000000000000ll);
    constexpr int kBelowIndex = 52 - kTableBits;
    const __m256i above_index = _mm256_set1_epi64x(~((std::int64_t{1} << kBelowIndex) - 1));
    const __m256i index_mask = _mm256_set1_epi64x(static_cast<std::int64_t>(kTableSize - 1));
    const __m256i bias = _mm256_set1_epi64x(1023);
    const auto& c = kTables.series;
    std::size_t k = 0;
    for (; k + 4 <= m; k += 4) {
        const __m256d d = _mm256_cvtps_pd(_mm_loadu_ps(in + k));
        const __m256d in_range = _mm256_and_pd(_mm256_cmp_pd(d, lowest, _CMP_GT_OQ), _mm256_cmp_pd(d, one, _CMP_LE_OQ));
        const __m256d x = _mm256_mul_pd(_mm256_add_pd(_mm256_blendv_pd(half, d, in_range), _mm256_set1_pd(0.055)),
                                        _mm256_set1_pd(1.0 / 1.055));
        // power_near, lane by lane.
        const __m256i bits = _mm256_castpd_si256(x);
        const __m256i binade = _mm256_sub_epi64(bias, _mm256_srli_epi64(bits, 52));
        const __m256i m_bits = _mm256_or_si256(_mm256_and_si256(bits, mantissa), exponent_zero);
        const __m256d mant = _mm256_castsi256_pd(m_bits);
        const __m256d m_i = _mm256_castsi256_pd(_mm256_and_si256(m_bits, above_index));
        const __m256i i = _mm256_and_si256(_mm256_srli_epi64(m_bits, kBelowIndex), index_mask);
        const __m256d r = _mm256_mul_pd(_mm256_sub_pd(mant, m_i), _mm256_i64gather_pd(kTables.inverse.data(), i, 8));
        const __m256d r2 = _mm256_mul_pd(r, r);
        const __m256d low = _mm256_add_pd(_mm256_set1_pd(c[0]), _mm256_mul_pd(r, _mm256_set1_pd(c[1])));
        const __m256d high = _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(c[2]), _mm256_mul_pd(r, _mm256_set1_pd(c[3]))),
                                           _mm256_mul_pd(r2, _mm256_set1_pd(c[4])));
        const __m256d series = _mm256_add_pd(low, _mm256_mul_pd(r2, high));
        const __m256d y = _mm256_mul_pd(_mm256_mul_pd(_mm256_i64gather_pd(kTables.binade.data(), binade, 8),
                                                      _mm256_i64gather_pd(kTables.power.data(), i, 8)),
                                        series);
        // near_a_rounding_boundary, lane by lane.
        const __m128 f = _mm256_cvtpd_ps(y);
        const __m128i f_bits = _mm_castps_si128(f);
        const __m256d f_d = _mm256_cvtps_pd(f);
        const __m256d below = _mm256_mul_pd(
            _mm256_add_pd(f_d, _mm256_cvtps_pd(_mm_castsi128_ps(_mm_sub_epi32(f_bits, _mm_set1_epi32(1))))), half);
        const __m256d above = _mm256_mul_pd(
            _mm256_add_pd(f_d, _mm256_cvtps_pd(_mm_castsi128_ps(_mm_add_epi32(f_bits, _mm_set1_epi32(1))))), half);
        const __m256d margin = _mm256_mul_pd(_mm256_set1_pd(kPowerMargin), y);
        const __m256d near = _mm256_or_pd(_mm256_cmp_pd(_mm256_sub_pd(y, below), margin, _CMP_LE_OQ),
                                          _mm256_cmp_pd(_mm256_sub_pd(above, y), margin, _CMP_LE_OQ));
        _mm_storeu_ps(power + k, f);
        const int ok = _mm256_movemask_pd(_mm256_andnot_pd(near, in_range));
        for (int lane = 0; lane < 4; ++lane) settled[k + lane] = static_cast<std::uint8_t>((ok >> lane) & 1);
    }
    powers_portable(in + k, power + k, settled + k, m - k);
}

bool has_avx2() {
    static const bool yes = __builtin_cpu_supports("avx2");
    return yes;
}

}  // namespace

void srgb_to_linear_floats(const float* in, float* out, std::size_t n, bool allow_avx2) {
    constexpr std::size_t kRun = 256;
    std::array<float, kRun> power;
    std::array<std::uint8_t, kRun> settled;
    const bool avx2 = allow_avx2 && has_avx2();
    for (std::size_t start = 0; start < n; start += kRun) {
        const std::size_t m = std::min(kRun, n - start);
        if (avx2) {
            powers_avx2(in + start, power.data(), settled.data(), m);
        } else {
            powers_portable(in + start, power.data(), settled.data(), m);
        }
        // Then the few the check sends to the double conversion, and those outside
        // the power's range (where that is cheap).
        for (std::size_t k = 0; k < m; ++k) {
            out[start + k] = settled[k] ? power[k] : static_cast<float>(srgb_to_linear(static_cast<double>(in[start + k])));
        }
    }
}

glm::vec3 linear_light(glm::vec3 srgb) {
    return {srgb_to_linear_float(srgb.r), srgb_to_linear_float(srgb.g), srgb_to_linear_float(srgb.b)};
}

}  // namespace imp
