#include "scan/scanner.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <unordered_map>

#include <fmt/format.h>

#include "base/memory_budget.hpp"
#include "base/text.hpp"
#include "source/utf8.hpp"

namespace imp {

namespace {

// How much of a curly-quoted string an error message repeats in straight quotes.
constexpr std::size_t kQuotedShown = 40;

const std::unordered_map<std::string_view, TokenKind>& keywords() {
    static const std::unordered_map<std::string_view, TokenKind> table{
        {"fn", TokenKind::Fn},     {"import", TokenKind::Import}, {"if", TokenKind::If},
        {"then", TokenKind::Then}, {"else", TokenKind::Else},     {"true", TokenKind::True},
        {"false", TokenKind::False}, {"let", TokenKind::Let},     {"in", TokenKind::In},
        {"for", TokenKind::For},
    };
    return table;
}

class Scanner {
public:
    Scanner(const SourceFile& file, FileId id, MemoryCharge& memory)
        : text_(file.text()), file_(id), memory_(memory) {}

    std::vector<Token> run() {
        try {
            while (true) {
                skip_blanks();
                if (pos_ >= text_.size()) break;
                start_ = pos_;
                scan_token();
                charge_last_text();
            }
        } catch (const LimitExceeded& e) {
            // The tokens so far stay (they parse as far as they go); the error marks
            // where the budget ran out, and the rest of the file is not read.
            start_ = std::min(start_, text_.size());
            pos_ = std::min(start_ + 1, text_.size());
            Token t;
            t.kind = TokenKind::Error;
            t.span = {file_, static_cast<std::uint32_t>(start_), static_cast<std::uint32_t>(pos_)};
            t.text = e.what();
            out_of_memory_ = true;
            tokens_.reserve(tokens_.size() + 2);
            tokens_.push_back(std::move(t));
            start_ = pos_ = text_.size();
        }
        start_ = pos_;
        push(TokenKind::End);
        return std::move(tokens_);
    }

private:
    void skip_blanks() {
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            if (c == ' ' || c == '\t' || c == '\r') {
                ++pos_;
            } else if (c == '#') {
                while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
            } else {
                break;
            }
        }
    }

    void scan_token() {
        char c = text_[pos_++];
        switch (c) {
        case '\n': return newline();
        case '(': ++depth_; return push(TokenKind::LeftParen);
        case '[': ++depth_; return push(TokenKind::LeftBracket);
        case ')': close(); return push(TokenKind::RightParen);
        case ']': close(); return push(TokenKind::RightBracket);
        case ',': return push(TokenKind::Comma);
        case ':': return push(TokenKind::Colon);
        case ';': return push(TokenKind::Semicolon);
        case '+': return push(match('+') ? TokenKind::PlusPlus : TokenKind::Plus);
        case '-': return push(TokenKind::Minus);
        case '*': return match('*') ? power_operator("**") : push(TokenKind::Star);
        case '/': return push(TokenKind::Slash);
        case '%': return push(TokenKind::Percent);
        case '&': return push(match('&') ? TokenKind::AmpAmp : TokenKind::Amp);
        case '|': return push(match('|') ? TokenKind::PipePipe : TokenKind::Pipe);
        case '!': return push(match('=') ? TokenKind::BangEqual : TokenKind::Bang);
        case '=': return push(match('=') ? TokenKind::EqualEqual : TokenKind::Equal);
        case '<': return push(match('=') ? TokenKind::LessEqual : TokenKind::Less);
        case '>': return push(match('=') ? TokenKind::GreaterEqual : TokenKind::Greater);
        case '"': return string();
        case '^': return power_operator("^");
        case '.':
            if (pos_ < text_.size() && is_digit(text_[pos_])) return number();
            return push(TokenKind::Dot);
        default: break;
        }
        if (is_digit(c)) return number();
        if (is_name_start(c)) return name();
        unexpected_character();
    }

    bool match(char expected) {
        if (pos_ < text_.size() && text_[pos_] == expected) {
            ++pos_;
            return true;
        }
        return false;
    }

    void close() {
        if (depth_ > 0) --depth_;
    }

    void newline() {
        bool soft = depth_ > 0 || (last_ && continues_line(*last_)) || next_line_continues();
        if (soft && starts_statement(pos_)) {
            soft = false;
            depth_ = 0;
        }
        push(TokenKind::Newline);
        tokens_.back().soft = soft;
    }

    // Whether the line starting at `at` (in column 1) can only be a new statement.
    bool starts_statement(std::size_t at) const {
        std::size_t end = at;
        if (end >= text_.size() || !is_name_start(text_[end])) return false;
        while (end < text_.size() && is_name_char(text_[end])) ++end;
        std::string_view word = text_.substr(at, end - at);
        if (word == "fn" || word == "import") return true;
        while (end < text_.size() && (text_[end] == ' ' || text_[end] == '\t')) ++end;
        if (word == "param" && end < text_.size() && is_name_start(text_[end])) return true;
        return end < text_.size() && text_[end] == '=' &&
               (end + 1 >= text_.size() || text_[end + 1] != '=');
    }

    // Whether the next line with a token on it begins with a keyword that cannot start
    // a statement (`then`, `else`, `in`), so that it continues this one.
    // The blank and comment lines before that line are read once, not once per line.
    bool next_line_continues() {
        if (!last_) return false;
        if (pos_ <= next_token_at_ && next_token_at_ != kUnknown) return next_line_continues_;
        std::size_t at = pos_;
        while (at < text_.size()) {
            char c = text_[at];
            if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
                ++at;
            } else if (c == '#') {
                while (at < text_.size() && text_[at] != '\n') ++at;
            } else {
                break;
            }
        }
        std::size_t end = at;
        while (end < text_.size() && is_name_char(text_[end])) ++end;
        auto it = keywords().find(text_.substr(at, end - at));
        next_token_at_ = at;
        next_line_continues_ = it != keywords().end() && continues_previous_line(it->second);
        return next_line_continues_;
    }

    void number() {
        pos_ = start_;
        while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
        if (pos_ + 1 < text_.size() && text_[pos_] == '.' && is_digit(text_[pos_ + 1])) {
            ++pos_;
            while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
        }
        if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
            std::size_t mark = pos_++;
            if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
            if (pos_ >= text_.size() || !is_digit(text_[pos_])) {
                pos_ = mark + 1;
                while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
                return error(fmt::format("malformed number `{}`: the exponent needs digits, "
                                         "as in 2e-3",
                                         lexeme()));
            }
            while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
        }
        if (pos_ < text_.size() && is_name_char(text_[pos_])) {
            while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
            return error(fmt::format("malformed number `{}`", lexeme()));
        }
        std::string_view digits = lexeme();
        double value = 0.0;
        auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        // from_chars does not accept a leading '.', so ".5" is read as "0.5".
        if (digits[0] == '.') {
            std::string padded = "0" + std::string(digits);
            auto r = std::from_chars(padded.data(), padded.data() + padded.size(), value);
            ec = r.ec;
        }
        if (ec == std::errc::result_out_of_range)
            return error(fmt::format("number `{}` is out of range", digits));
        push(TokenKind::Number);
        tokens_.back().number = value;
    }

    void name() {
        while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
        std::string_view word = lexeme();
        auto it = keywords().find(word);
        if (it != keywords().end()) return push(it->second);
        push(TokenKind::Identifier);
        tokens_.back().text = std::string(word);
    }

    void string() {
        std::string value;
        while (true) {
            if (pos_ >= text_.size() || text_[pos_] == '\n')
                return error("unterminated string: a closing `\"` is missing on this line");
            char c = text_[pos_++];
            if (c == '"') break;
            if (c != '\\') {
                value += c;
                continue;
            }
            if (pos_ >= text_.size() || text_[pos_] == '\n')
                return error("unterminated string: a closing `\"` is missing on this line");
            char e = text_[pos_++];
            if (e == 'n') value += '\n';
            else if (e == '"') value += '"';
            else if (e == '\\') value += '\\';
            else {
                // Report the bad escape but keep scanning the string to its end.
                std::size_t escape_at = pos_ - 2;
                Utf8Step step = decode_utf8(text_, pos_ - 1);
                std::string shown(text_.substr(pos_ - 1, step.length));
                pos_ = pos_ - 1 + step.length;
                Token bad{TokenKind::Error,
                          {file_, static_cast<std::uint32_t>(escape_at),
                           static_cast<std::uint32_t>(pos_)},
                          fmt::format("unknown escape `\\{}` in string; the escapes are \\\", "
                                      "\\\\ and \\n",
                                      shown),
                          0.0, false};
                make_room();
                tokens_.push_back(std::move(bad));
                charge_last_text();
            }
        }
        push(TokenKind::String);
        tokens_.back().text = std::move(value);
    }

    void unexpected_character() {
        Utf8Step step = decode_utf8(text_, start_);
        pos_ = start_ + step.length;
        if (step.valid) {
            if (const char* quote = curly_quote_name(step.code)) return curly_quote(step.code, quote);
        }
        error(fmt::format("unexpected {}", describe_character(step, text_.substr(start_, step.length))));
    }

    static std::string describe_character(Utf8Step step, std::string_view bytes) {
        if (!step.valid) return fmt::format("byte 0x{:02x}", static_cast<unsigned char>(bytes[0]));
        if (step.code < 0x20 || step.code == 0x7F || step.code >= 0x80)
            return fmt::format("character U+{:04X}", static_cast<std::uint32_t>(step.code));
        return fmt::format("character `{}`", bytes);
    }

    // Word processors turn " into these; imp strings take the straight quote only.
    static const char* curly_quote_name(char32_t code) {
        switch (code) {
        case 0x2018: return "LEFT SINGLE QUOTATION MARK";
        case 0x2019: return "RIGHT SINGLE QUOTATION MARK";
        case 0x201C: return "LEFT DOUBLE QUOTATION MARK";
        case 0x201D: return "RIGHT DOUBLE QUOTATION MARK";
        default: return nullptr;
        }
    }

    // One error for a whole curly-quoted string on one line (so its closing quote is
    // not a second mistake), suggesting the same text in straight quotes.
    void curly_quote(char32_t code, const char* name) {
        std::string message = fmt::format("unexpected character U+{:04X} {}; strings take straight double quotes",
                                          static_cast<std::uint32_t>(code), name);
        for (std::size_t at = pos_; at < text_.size() && text_[at] != '\n';) {
            Utf8Step step = decode_utf8(text_, at);
            if (step.valid && curly_quote_name(step.code)) {
                std::string_view inside = text_.substr(pos_, at - pos_);
                pos_ = at + step.length;
                if (count_code_points(inside) <= kQuotedShown && inside.find('"') == std::string_view::npos)
                    return error(fmt::format("{}: write \"{}\"", message, inside));
                return error(message + " `\"`");
            }
            at += step.length;
        }
        error(message + " `\"`");
    }

    // `^` and `**` are powers elsewhere; imp spells it pow(). With a plain number or
    // name on each side the suggestion is the exact rewrite.
    void power_operator(std::string_view op) {
        std::string base = operand_before(), exponent = operand_after();
        std::string call = !base.empty() && !exponent.empty() ? fmt::format("pow({}, {})", base, exponent)
                                                              : "pow(base, exponent)";
        error(fmt::format("imp has no `{}` operator; for a power write {}", op, call));
    }

    // The previous token's text when it is a number or a name on this line, else "".
    std::string operand_before() const {
        if (tokens_.empty()) return {};
        const Token& t = tokens_.back();
        if (t.kind != TokenKind::Number && t.kind != TokenKind::Identifier) return {};
        if (tokens_.size() > 1 && tokens_[tokens_.size() - 2].kind == TokenKind::Dot) return {};
        return std::string(text_.substr(t.span.begin, t.span.end - t.span.begin));
    }

    // The number or name that follows on this line, else "".
    std::string operand_after() const {
        std::size_t at = pos_;
        while (at < text_.size() && (text_[at] == ' ' || text_[at] == '\t')) ++at;
        std::size_t end = at;
        if (end < text_.size() && is_name_start(text_[end])) {
            while (end < text_.size() && is_name_char(text_[end])) ++end;
        } else {
            while (end < text_.size() && (is_digit(text_[end]) || text_[end] == '.')) ++end;
        }
        if (end < text_.size() && (is_name_char(text_[end]) || text_[end] == '(' || text_[end] == '[' ||
                                   text_[end] == '.'))
            return {};   // more than a plain operand: a call, an index, a method, an exponent
        return std::string(text_.substr(at, end - at));
    }

    std::string_view lexeme() const { return text_.substr(start_, pos_ - start_); }

    void error(std::string message) {
        push(TokenKind::Error);
        tokens_.back().text = std::move(message);
    }

    // The token list grows by doubling, each step charged before it is allocated.
    void make_room() {
        if (tokens_.size() < tokens_.capacity() || out_of_memory_) return;
        std::size_t grown = std::max<std::size_t>(64, 2 * tokens_.capacity());
        memory_.add((grown - tokens_.capacity()) * sizeof(Token));
        tokens_.reserve(grown);
    }

    void charge_last_text() {
        if (!tokens_.empty()) memory_.add(heap_bytes(tokens_.back().text));
    }

    void push(TokenKind kind) {
        make_room();
        Token t;
        t.kind = kind;
        t.span = {file_, static_cast<std::uint32_t>(start_), static_cast<std::uint32_t>(pos_)};
        tokens_.push_back(std::move(t));
        if (kind != TokenKind::Newline && kind != TokenKind::Error) last_ = kind;
    }

    std::string_view text_;
    FileId file_;
    std::size_t pos_ = 0;
    std::size_t start_ = 0;
    std::size_t depth_ = 0;             // open brackets
    std::optional<TokenKind> last_;     // last significant token
    static constexpr std::size_t kUnknown = ~std::size_t{0};
    std::size_t next_token_at_ = kUnknown;   // what next_line_continues last found
    bool next_line_continues_ = false;
    MemoryCharge& memory_;
    bool out_of_memory_ = false;
    std::vector<Token> tokens_;
};

}  // namespace

std::vector<Token> scan(const SourceFile& file, FileId id, MemoryCharge& memory) {
    return Scanner(file, id, memory).run();
}

std::vector<std::string_view> keyword_names() {
    std::vector<std::string_view> names;
    for (const auto& [name, kind] : keywords()) names.push_back(name);
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace imp
