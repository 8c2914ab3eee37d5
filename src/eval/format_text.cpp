#include "eval/format_text.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/memory_budget.hpp"
#include "source/utf8.hpp"

namespace imp {

namespace {

// Beyond these a spec is surely a mistake (a double has 17 significant digits).
constexpr int kMaxPrecision = 100;
constexpr std::size_t kMaxWidth = 10000;
constexpr std::size_t kMaxValueNumber = 1000000;

struct Spec {
    std::string fill = " ";   // one character, possibly several bytes
    char align = 0;           // '<', '>', '^' or 0: left for text, right for numbers
    char sign = '-';          // '-' (only negatives), '+' or ' '
    bool zero = false;
    std::size_t width = 0;
    std::optional<int> precision;
    char type = 0;            // 'f', 'e', 'g', '%' or 0
    bool wants_number() const { return sign != '-' || zero || precision || type; }
};

struct Failure {
    FormatProblem problem;
};

[[noreturn]] void fail(std::string message, std::optional<std::size_t> value = std::nullopt) {
    throw Failure{{std::move(message), value}};
}

// Reads a run of digits at `at` as a number at most `most`; `what` names it in errors.
std::size_t read_count(std::string_view spec, std::size_t& at, std::size_t most, std::string_view what,
                       std::string_view placeholder) {
    std::size_t n = 0;
    while (at < spec.size() && spec[at] >= '0' && spec[at] <= '9') {
        n = n * 10 + static_cast<std::size_t>(spec[at++] - '0');
        if (n > most) fail(fmt::format("the {} in `{}` is more than {}", what, placeholder, most));
    }
    return n;
}

Spec parse_spec(std::string_view spec, std::string_view placeholder) {
    Spec s;
    std::size_t at = 0;
    auto is_align = [](char c) { return c == '<' || c == '>' || c == '^'; };
    // A fill character is whatever comes before an alignment.
    if (!spec.empty()) {
        Utf8Step first = decode_utf8(spec, 0);
        std::size_t after = first.length;
        if (after < spec.size() && is_align(spec[after]) && spec[0] != '{' && spec[0] != '}') {
            s.fill = std::string(spec.substr(0, after));
            s.align = spec[after];
            at = after + 1;
        } else if (is_align(spec[0])) {
            s.align = spec[0];
            at = 1;
        }
    }
    if (at < spec.size() && (spec[at] == '+' || spec[at] == ' ' || spec[at] == '-')) s.sign = spec[at++];
    if (at < spec.size() && spec[at] == '0') {
        s.zero = true;
        ++at;
    }
    s.width = read_count(spec, at, kMaxWidth, "width", placeholder);
    if (at < spec.size() && spec[at] == '.') {
        ++at;
        if (at >= spec.size() || spec[at] < '0' || spec[at] > '9')
            fail(fmt::format("`{}` has a `.` without a precision after it; write, say, `{{:.3f}}` for 3 decimals",
                             placeholder));
        s.precision = static_cast<int>(read_count(spec, at, kMaxPrecision, "precision", placeholder));
    }
    if (at < spec.size()) {
        char c = spec[at];
        if (c == 'f' || c == 'e' || c == 'g' || c == '%') {
            s.type = c;
            ++at;
        }
    }
    if (at < spec.size())
        fail(fmt::format("`{}` is not a format spec imp knows: after `:` come [[fill]align][sign][0][width]"
                         "[.precision][type], with the types f, e, g and %, as in `{{:.3f}}` or `{{:>8}}`",
                         placeholder));
    return s;
}

std::string number_text(double v, const Spec& s) {
    std::string out;
    if (!s.precision && !s.type) {
        out = format_number(v);
    } else {
        const int precision = s.precision.value_or(6);
        switch (s.type) {
        case 'f': out = fmt::format("{:.{}f}", v, precision); break;
        case 'e': out = fmt::format("{:.{}e}", v, precision); break;
        case '%': out = fmt::format("{:.{}f}%", v * 100.0, precision); break;
        default: out = fmt::format("{:.{}g}", v, std::max(precision, 1)); break;
        }
    }
    if (!out.starts_with('-') && s.sign != '-') out.insert(out.begin(), s.sign);
    return out;
}

// A number, or a vector of them (at any depth), with the number spec applied to each.
std::string numbers_text(const Value& v, const Spec& s, std::size_t index, std::string_view placeholder) {
    if (v.is_number()) return number_text(v.as_number(), s);
    if (!v.is_vector())
        fail(fmt::format("`{}` formats a number, but value {} is {}", placeholder, index,
                         v.is_string() ? "a string" : "a " + std::string(v.type_name())),
             index);
    std::string out = "[";
    const auto& items = v.as_vector();
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i) out += ", ";
        out += numbers_text(items[i], s, index, placeholder);
        check_memory_room(out.size());
    }
    return out + "]";
}

std::string padded(std::string text, const Spec& s, bool number) {
    const std::size_t length = count_code_points(text);
    if (length >= s.width) return text;
    const std::size_t pad = s.width - length;
    check_memory_room(text.size() + pad * s.fill.size());
    if (s.zero && number && !s.align) {
        // After the sign: -0012.5
        std::size_t at = !text.empty() && (text[0] == '-' || text[0] == '+' || text[0] == ' ') ? 1 : 0;
        text.insert(at, pad, '0');
        return text;
    }
    char align = s.align ? s.align : number ? '>' : '<';
    std::size_t before = align == '>' ? pad : align == '^' ? pad / 2 : 0;
    std::string out;
    for (std::size_t i = 0; i < before; ++i) out += s.fill;
    out += text;
    for (std::size_t i = before; i < pad; ++i) out += s.fill;
    return out;
}

class Formatter {
public:
    Formatter(std::string_view pattern, const std::vector<Value>& values)
        : pattern_(pattern), values_(values), used_(values.size(), false) {}

    std::string run() {
        std::string out;
        std::size_t at = 0;
        while (at < pattern_.size()) {
            char c = pattern_[at];
            if (c == '}') {
                if (at + 1 < pattern_.size() && pattern_[at + 1] == '}') {
                    out += '}';
                    at += 2;
                    continue;
                }
                fail("a `}` in the format string has no `{` before it; write `}}` for a brace itself");
            }
            if (c != '{') {
                out += c;
                ++at;
                continue;
            }
            if (at + 1 < pattern_.size() && pattern_[at + 1] == '{') {
                out += '{';
                at += 2;
                continue;
            }
            std::size_t close = pattern_.find('}', at);
            std::size_t nested = pattern_.find('{', at + 1);
            if (close == std::string_view::npos || nested < close)
                fail("a `{` in the format string has no `}` after it; write `{{` for a brace itself");
            out += placeholder(pattern_.substr(at, close + 1 - at));
            check_memory_room(out.size());
            at = close + 1;
        }
        for (std::size_t i = 0; i < used_.size(); ++i)
            if (!used_[i])
                fail(fmt::format("value {} is not used: the format string has {} for {} {}", i,
                                 placeholders_ == 1 ? "1 placeholder" : fmt::format("{} placeholders", placeholders_),
                                 values_.size(), values_.size() == 1 ? "value" : "values"),
                     i);
        return out;
    }

private:
    // `{...}` with its braces.
    std::string placeholder(std::string_view whole) {
        ++placeholders_;
        std::string_view inside = whole.substr(1, whole.size() - 2);
        std::size_t colon = inside.find(':');
        std::string_view number = inside.substr(0, colon);
        std::string_view spec_text = colon == std::string_view::npos ? std::string_view() : inside.substr(colon + 1);
        std::size_t index = 0;
        if (number.empty()) {
            if (numbered_) fail(mixing());
            automatic_ = true;
            index = next_++;
            if (index >= values_.size())
                fail(fmt::format("the format string has more placeholders than the {} {} after it", values_.size(),
                                 values_.size() == 1 ? "value" : "values"));
        } else {
            if (automatic_) fail(mixing());
            numbered_ = true;
            std::size_t at = 0;
            index = read_count(number, at, kMaxValueNumber, "value number", whole);
            if (at != number.size())
                fail(fmt::format("`{}` is not a placeholder: inside the braces come a value number (or nothing), "
                                 "then `:` and a spec, as in `{{}}`, `{{1}}` or `{{:.3f}}`",
                                 whole));
            if (index >= values_.size())
                fail(fmt::format("`{}` asks for value {}, but {} after the format string (they count from 0)", whole,
                                 index,
                                 values_.size() == 1 ? std::string("1 value comes")
                                                     : fmt::format("{} values come", values_.size())));
        }
        used_[index] = true;
        const Spec spec = parse_spec(spec_text, whole);
        const Value& v = values_[index];
        if (spec.wants_number()) return padded(numbers_text(v, spec, index, whole), spec, true);
        return padded(display_value(v), spec, v.is_number());
    }

    static std::string mixing() {
        return "the format string mixes `{}` with numbered placeholders such as `{0}`; use one kind";
    }

    std::string_view pattern_;
    const std::vector<Value>& values_;
    std::vector<bool> used_;
    std::size_t next_ = 0, placeholders_ = 0;
    bool automatic_ = false, numbered_ = false;
};

}  // namespace

std::variant<std::string, FormatProblem> format_text(std::string_view pattern, const std::vector<Value>& values) {
    try {
        return Formatter(pattern, values).run();
    } catch (Failure& f) {
        return std::move(f.problem);
    }
}

}  // namespace imp
