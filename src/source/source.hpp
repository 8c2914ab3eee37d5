#pragma once
// Source text and the spans that point into it. Every token, AST node and error
// carries a Span (a byte range in one file); line and column are computed only when
// an error is printed.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace imp {

using FileId = std::uint32_t;
inline constexpr FileId kNoFile = ~FileId{0};

// Files larger than this are refused, so that byte offsets always fit in 32 bits.
inline constexpr std::size_t kMaxSourceBytes = std::size_t{1} << 28;

struct Span {
    FileId file = kNoFile;
    std::uint32_t begin = 0;   // byte offset of the first byte
    std::uint32_t end = 0;     // one past the last byte

    bool has_file() const { return file != kNoFile; }
    // The smallest span covering both (they must be in the same file).
    static Span cover(Span a, Span b);
};

// 1-based line and column; the column counts characters (code points), not bytes.
struct LineCol {
    std::uint32_t line = 1;
    std::uint32_t column = 1;
};

class SourceFile {
public:
    SourceFile(std::string name, std::string text);

    const std::string& name() const { return name_; }
    const std::string& text() const { return text_; }
    LineCol location(std::uint32_t offset) const;
    std::uint32_t line_count() const { return static_cast<std::uint32_t>(line_starts_.size()); }
    std::uint32_t line_start(std::uint32_t line) const { return line_starts_[line - 1]; }
    // The text of a 1-based line, without its line break.
    std::string_view line_text(std::uint32_t line) const;

private:
    std::string name_;
    std::string text_;
    std::vector<std::uint32_t> line_starts_;
};

// Owns every file of a run; FileIds index into it and stay valid for its lifetime.
class SourceMap {
public:
    FileId add(std::string name, std::string text);
    const SourceFile& file(FileId id) const { return *files_[id]; }
    std::size_t size() const { return files_.size(); }

private:
    std::vector<std::unique_ptr<SourceFile>> files_;
};

}  // namespace imp
