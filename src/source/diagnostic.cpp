#include "source/diagnostic.hpp"

#include <algorithm>
#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "source/utf8.hpp"

namespace imp {

Diagnostic Diagnostic::error(Span span, std::string message) {
    return {Severity::Error, span, std::move(message), true, {}};
}

Diagnostic Diagnostic::warning(Span span, std::string message) {
    return {Severity::Warning, span, std::move(message), true, {}};
}

Diagnostic Diagnostic::note(Span span, std::string message, bool show_source) {
    return {Severity::Note, span, std::move(message), show_source, {}};
}

std::string describe_location(const SourceMap& sources, Span span) {
    if (!span.has_file()) return "imp";
    const SourceFile& file = sources.file(span.file);
    LineCol at = file.location(span.begin);
    return fmt::format("{}:{}:{}", file.name(), at.line, at.column);
}

namespace {

// Long lines (minified or binary input) are shown as a window around the error.
constexpr std::size_t kMaxShownColumns = 100;
constexpr std::size_t kContextBefore = 40;

// One printable glyph per source character: invalid bytes and control characters
// (C0, DEL and C1) become U+FFFD so that the terminal shows exactly one column for
// each.
struct Glyph {
    std::string text;
    std::uint32_t offset;   // byte offset in the line
};

std::vector<Glyph> glyphs_of(std::string_view line) {
    std::vector<Glyph> out;
    for (std::size_t pos = 0; pos < line.size();) {
        Utf8Step step = decode_utf8(line, pos);
        std::string text;
        if (!step.valid || (step.code < 0x20 && step.code != '\t') || (step.code >= 0x7F && step.code < 0xA0))
            text = "\xEF\xBF\xBD";
        else
            text.assign(line.substr(pos, step.length));
        out.push_back({std::move(text), static_cast<std::uint32_t>(pos)});
        pos += step.length;
    }
    return out;
}

// SGR sequences; empty where the style has no colour.
struct Paint {
    bool on;
    const char* operator()(const char* sgr) const { return on ? sgr : ""; }
};
constexpr const char* kBold = "\033[1m";
constexpr const char* kReset = "\033[0m";
constexpr const char* kGreen = "\033[32m";

const char* label_colour(Severity s) {
    return s == Severity::Error ? "\033[1;31m" : s == Severity::Warning ? "\033[1;35m" : "\033[1;36m";
}

void render_snippet(std::ostream& out, const SourceFile& file, Span span, Paint paint) {
    LineCol at = file.location(span.begin);
    std::string_view line = file.line_text(at.line);
    std::uint32_t line_begin = file.line_start(at.line);
    std::vector<Glyph> glyphs = glyphs_of(line);

    // The underlined glyphs: [first, last), at least one (a caret past the end of the
    // line marks "here", e.g. a missing token at end of line).
    std::size_t first = at.column - 1;
    std::uint32_t end_in_line =
        std::min<std::uint32_t>(span.end, line_begin + static_cast<std::uint32_t>(line.size())) -
        line_begin;
    std::size_t last = first;
    while (last < glyphs.size() && glyphs[last].offset < end_in_line) ++last;
    if (last == first) last = first + 1;

    std::size_t from = 0, to = glyphs.size();
    if (glyphs.size() > kMaxShownColumns) {
        from = first > kContextBefore ? first - kContextBefore : 0;
        to = std::min(glyphs.size(), from + kMaxShownColumns);
        last = std::min(last, std::max(to, first + 1));
    }

    std::string number = std::to_string(at.line);
    std::string gutter(number.size(), ' ');
    std::string shown, marks;
    if (from > 0) { shown += "..."; marks += "   "; }
    for (std::size_t i = from; i < to; ++i) {
        shown += glyphs[i].text;
        if (i < first) marks += glyphs[i].text == "\t" ? '\t' : ' ';
    }
    if (to < glyphs.size()) shown += "...";
    marks += '^';
    for (std::size_t i = first + 1; i < last; ++i) marks += '~';

    out << ' ' << number << " | " << shown << '\n';
    out << ' ' << gutter << " | " << paint(kGreen) << marks << paint(kReset) << '\n';
}

}  // namespace

void render_diagnostic(std::ostream& out, const SourceMap& sources, const Diagnostic& d, DiagnosticStyle style) {
    const Paint paint{style.colour};
    const char* label = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "note";
    out << paint(kBold) << describe_location(sources, d.span) << ":" << paint(kReset) << ' '
        << paint(label_colour(d.severity)) << label << ":" << paint(kReset) << ' '
        << escape_control_characters(d.message) << '\n';
    if (d.show_source && d.span.has_file()) render_snippet(out, sources.file(d.span.file), d.span, paint);
    for (const Diagnostic& n : d.notes) render_diagnostic(out, sources, n, style);
}

std::string render_diagnostic(const SourceMap& sources, const Diagnostic& d, DiagnosticStyle style) {
    std::ostringstream out;
    render_diagnostic(out, sources, d, style);
    return out.str();
}

}  // namespace imp
