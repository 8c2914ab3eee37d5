#include "parse/parser.hpp"

#include <algorithm>
#include <optional>
#include <type_traits>
#include <unordered_map>

#include <fmt/format.h>

#include "scan/scanner.hpp"
#include "source/suggest.hpp"

namespace imp {

namespace {

// Thrown to abandon the current statement; caught at the statement boundary.
struct SyntaxError {
    Diagnostic diagnostic;
    bool at_end = false;
};

// Thrown when nesting exceeds the limit; ends the whole parse.
struct TooDeep {
    Diagnostic diagnostic;
};

struct BinaryInfo {
    BinaryOp op;
    int precedence;
};

// Precedence, loosest first: || && comparisons | & (+ ++ -) (* / %). Unary operators
// and postfix forms bind tighter than all of these.
std::optional<BinaryInfo> binary_info(TokenKind kind) {
    switch (kind) {
    case TokenKind::PipePipe: return BinaryInfo{BinaryOp::Or, 1};
    case TokenKind::AmpAmp: return BinaryInfo{BinaryOp::And, 2};
    case TokenKind::EqualEqual: return BinaryInfo{BinaryOp::Equal, 3};
    case TokenKind::BangEqual: return BinaryInfo{BinaryOp::NotEqual, 3};
    case TokenKind::Less: return BinaryInfo{BinaryOp::Less, 3};
    case TokenKind::LessEqual: return BinaryInfo{BinaryOp::LessEqual, 3};
    case TokenKind::Greater: return BinaryInfo{BinaryOp::Greater, 3};
    case TokenKind::GreaterEqual: return BinaryInfo{BinaryOp::GreaterEqual, 3};
    case TokenKind::Pipe: return BinaryInfo{BinaryOp::Union, 4};
    case TokenKind::Amp: return BinaryInfo{BinaryOp::Intersect, 5};
    case TokenKind::Plus: return BinaryInfo{BinaryOp::Add, 6};
    case TokenKind::PlusPlus: return BinaryInfo{BinaryOp::Concat, 6};
    case TokenKind::Minus: return BinaryInfo{BinaryOp::Subtract, 6};
    case TokenKind::Star: return BinaryInfo{BinaryOp::Multiply, 7};
    case TokenKind::Slash: return BinaryInfo{BinaryOp::Divide, 7};
    case TokenKind::Percent: return BinaryInfo{BinaryOp::Modulo, 7};
    default: return std::nullopt;
    }
}

constexpr int kComparisonPrecedence = 3;

// The longest value a "write `r: 1`" suggestion repeats; longer ones become `...`.
constexpr std::size_t kShownValueBytes = 40;

class Parser {
public:
    Parser(const SourceFile& file, FileId id) : file_(file), tokens_(scan(file, id, token_memory_)) {
        skip_soft();
    }

    ParseResult program() {
        ParseResult result;
        result.program = std::make_unique<Program>();
        result.program->file = tokens_.front().span.file;
        try {
            while (true) {
                skip_separators();
                if (check(TokenKind::End)) break;
                try {
                    Stmt stmt = statement();
                    expect_statement_end();
                    result.program->statements.push_back(std::move(stmt));
                } catch (SyntaxError& e) {
                    if (!report(std::move(e))) break;
                    synchronize();
                }
                if (errors_.size() >= kMaxSyntaxErrors) break;
            }
        } catch (TooDeep& e) {
            report_fatal(std::move(e));
        } catch (const LimitExceeded& e) {
            report_fatal(out_of_memory(e));
        }
        finish(result.errors, result.incomplete);
        result.program->memory = std::move(syntax_memory_);
        return result;
    }

    ExpressionParseResult single_expression() {
        ExpressionParseResult result;
        try {
            skip_separators();
            ExprPtr e = expression();
            skip_separators();
            if (!check(TokenKind::End)) throw error_here("the end of the expression");
            result.expr = std::move(e);
        } catch (SyntaxError& e) {
            report(std::move(e));
        } catch (TooDeep& e) {
            report_fatal(std::move(e));
        } catch (const LimitExceeded& e) {
            report_fatal(out_of_memory(e));
        }
        finish(result.errors, result.incomplete);
        if (!result.errors.empty()) result.expr.reset();
        result.memory = std::move(syntax_memory_);
        return result;
    }

private:
    // ---- Token access. pos_ always rests on a token that is not a soft newline.

    const Token& peek() const { return tokens_[pos_]; }
    bool check(TokenKind kind) const { return peek().kind == kind; }

    // The significant token after the current one.
    const Token& peek_next() const {
        std::size_t i = pos_ + 1;
        while (i < tokens_.size() && tokens_[i].kind == TokenKind::Newline && tokens_[i].soft) ++i;
        return tokens_[std::min(i, tokens_.size() - 1)];
    }

    const Token& advance() {
        const Token& t = tokens_[pos_];
        previous_ = t.span;
        previous_kind_ = t.kind;
        if (t.kind != TokenKind::End) {
            ++pos_;
            skip_soft();
        }
        return t;
    }

    bool match(TokenKind kind) {
        if (!check(kind)) return false;
        advance();
        return true;
    }

    void skip_soft() {
        while (tokens_[pos_].kind == TokenKind::Newline && tokens_[pos_].soft) ++pos_;
    }

    void skip_separators() {
        while (check(TokenKind::Newline) || check(TokenKind::Semicolon)) advance();
    }

    const Token& expect(TokenKind kind, std::string_view what) {
        if (!check(kind)) throw error_here(what);
        return advance();
    }

    // ---- Errors

    SyntaxError error_at(Span span, std::string message) const {
        return {Diagnostic::error(span, std::move(message)), false};
    }

    // "expected X, found Y" at the current token (or the scanner's own message when
    // the current token is one it could not read).
    SyntaxError error_here(std::string_view expected) const {
        const Token& t = peek();
        if (t.kind == TokenKind::Error) return {Diagnostic::error(t.span, t.text), false};
        SyntaxError e{Diagnostic::error(t.span, fmt::format("expected {}, found {}", expected,
                                                            describe_token(t))),
                      t.kind == TokenKind::End};
        return e;
    }

    SyntaxError unclosed(const Token& open, std::string_view close) const {
        SyntaxError e = error_here(fmt::format("`{}` to close the `{}`", close,
                                               file_.text().substr(open.span.begin, 1)));
        // A token the scanner could not read speaks for itself: the bracket is not the news.
        if (peek().kind != TokenKind::Error) e.diagnostic.notes.push_back(Diagnostic::note(open.span, "opened here"));
        return e;
    }

    // An expression is missing. At the end of a line or of the input, after an
    // operator, the operator is what needs finishing: point at it rather than at the
    // empty place after it.
    SyntaxError missing_expression() const {
        bool line_ends = check(TokenKind::Newline) || check(TokenKind::Semicolon) || check(TokenKind::End);
        if (!line_ends || !wants_operand(previous_kind_)) return error_here("an expression");
        SyntaxError e = error_at(previous_, fmt::format("expected an expression after {}",
                                                         token_kind_name(previous_kind_)));
        e.at_end = check(TokenKind::End);
        return e;
    }

    // Tokens that must be followed by an expression.
    static bool wants_operand(TokenKind kind) {
        switch (kind) {
        case TokenKind::Minus: case TokenKind::Bang: case TokenKind::Equal: case TokenKind::Colon:
        case TokenKind::If: case TokenKind::Then: case TokenKind::Else: case TokenKind::In:
            return true;
        default: return binary_info(kind).has_value();
        }
    }

    // `f(r = 1)` and `fn f(r: 1)`: a named argument written like a parameter
    // default, or the other way round. Reads the value to show the rewrite.
    SyntaxError wrong_separator(const Token& name, std::string_view what, TokenKind right) {
        const Token& wrong = advance();
        std::string value = "...";
        try {
            ExprPtr v = expression();
            std::string_view text = std::string_view(file_.text()).substr(v->span.begin, v->span.end - v->span.begin);
            if (text.find('\n') == std::string_view::npos && text.size() <= kShownValueBytes) value = text;
        } catch (SyntaxError&) {
            // The value has a mistake of its own; the separator is reported first.
        }
        std::string_view sep = right == TokenKind::Colon ? ": " : " = ";
        return error_at(wrong.span, fmt::format("{} take {}, not {}: write `{}{}{}`", what,
                                                token_kind_name(right), token_kind_name(wrong.kind),
                                                name.text, sep, value));
    }

    static bool is_keyword(TokenKind kind) {
        switch (kind) {
        case TokenKind::Fn: case TokenKind::Import: case TokenKind::If: case TokenKind::Then:
        case TokenKind::Else: case TokenKind::True: case TokenKind::False: case TokenKind::Let:
        case TokenKind::In: case TokenKind::For:
            return true;
        default: return false;
        }
    }

    // `in = 3`, `for i in ...` with a keyword where a name belongs.
    SyntaxError keyword_as_name() const {
        return error_at(peek().span, fmt::format("{} is a keyword, so it cannot be a name; choose another name",
                                                 token_kind_name(peek().kind)));
    }

    // A name that the construct binds; `what` says which, for the error.
    const Token& expect_name(std::string_view what) {
        if (is_keyword(peek().kind)) throw keyword_as_name();
        return expect(TokenKind::Identifier, what);
    }

    // Returns false once the error limit is reached.
    bool report(SyntaxError e) {
        if (errors_.empty()) incomplete_ = e.at_end;
        errors_.push_back(std::move(e.diagnostic));
        return errors_.size() < kMaxSyntaxErrors;
    }

    void report_fatal(TooDeep e) {
        if (errors_.size() < kMaxSyntaxErrors) errors_.push_back(std::move(e.diagnostic));
    }

    void finish(std::vector<Diagnostic>& errors, bool& incomplete) {
        if (errors_.size() >= kMaxSyntaxErrors)
            errors_.back().notes.push_back(Diagnostic::note(
                Span{}, fmt::format("stopped after {} errors", kMaxSyntaxErrors), false));
        errors = std::move(errors_);
        incomplete = incomplete_;
    }

    // Skips to the end of the broken statement, reporting any unreadable tokens on
    // the way (each is a mistake of its own).
    void synchronize() {
        while (true) {
            const Token& t = tokens_[pos_];
            if (t.kind == TokenKind::End) return;
            ++pos_;
            if ((t.kind == TokenKind::Newline && !t.soft) || t.kind == TokenKind::Semicolon) break;
            if (t.kind == TokenKind::Error && pos_ - 1 != last_reported_error_token()) {
                if (!report({Diagnostic::error(t.span, t.text), false})) break;
            }
        }
        skip_soft();
    }

    // The index of the token the last reported error was about, so that
    // synchronize() does not report a scanner error twice.
    std::size_t last_reported_error_token() const {
        if (errors_.empty()) return ~std::size_t{0};
        for (std::size_t i = 0; i < tokens_.size(); ++i)
            if (tokens_[i].kind == TokenKind::Error && tokens_[i].span.begin == errors_.back().span.begin &&
                tokens_[i].span.end == errors_.back().span.end)
                return i;
        return ~std::size_t{0};
    }

    // ---- Nesting limits

    struct DepthGuard {
        Parser& parser;
        explicit DepthGuard(Parser& p) : parser(p) {
            if (++parser.depth_ > kMaxNesting) {
                --parser.depth_;
                throw TooDeep{Diagnostic::error(
                    parser.peek().span,
                    fmt::format("expression is nested too deeply (more than {} levels)",
                                kMaxNesting))};
            }
        }
        ~DepthGuard() { --parser.depth_; }
        DepthGuard(const DepthGuard&) = delete;
        DepthGuard& operator=(const DepthGuard&) = delete;
    };

    // A new node, its memory charged to the budget: the node, the allocator's header,
    // its slot in the parent and `payload` (a name's or a string's heap storage).
    ExprPtr new_expr(std::size_t payload = 0) {
        syntax_memory_.add(sizeof(Expr) + 16 + sizeof(ExprPtr) + payload);
        return std::make_unique<Expr>();
    }

    TooDeep out_of_memory(const LimitExceeded& e) const { return {Diagnostic::error(peek().span, e.what())}; }

    template <typename Node>
    ExprPtr make(Span span, Node node, std::initializer_list<const Expr*> children) {
        std::size_t payload = 0;
        if constexpr (std::is_same_v<Node, NameRef>) payload = heap_bytes(node.name);
        if constexpr (std::is_same_v<Node, StringLiteral>) payload = heap_bytes(node.value);
        std::uint32_t below = 0;
        for (const Expr* c : children)
            if (c) below = std::max(below, c->height);
        return node_above(span, std::move(node), below, payload);
    }

    // A node whose children are `below` levels deep, `payload` its own heap bytes.
    template <typename Node>
    ExprPtr node_above(Span span, Node node, std::uint32_t below, std::size_t payload = 0) {
        auto e = new_expr(payload);
        e->span = span;
        e->node = std::move(node);
        e->height = below + 1;
        check_height(*e);
        return e;
    }

    void check_height(const Expr& e) const {
        if (e.height > kMaxNesting)
            throw TooDeep{Diagnostic::error(
                e.span, fmt::format("expression is nested too deeply (more than {} levels)",
                                    kMaxNesting))};
    }

    static std::uint32_t max_height(const std::vector<ExprPtr>& items) {
        std::uint32_t h = 0;
        for (const auto& i : items) h = std::max(h, i->height);
        return h;
    }

    // ---- Statements

    Stmt statement() {
        Span start = peek().span;
        Stmt stmt;
        if (check(TokenKind::Fn)) {
            stmt.node = function_definition();
        } else if (check(TokenKind::Import)) {
            stmt.node = import_statement();
        } else if (check(TokenKind::Identifier) && peek().text == "param" && peek_next().kind == TokenKind::Identifier) {
            stmt.node = parameter();
        } else if (check(TokenKind::Identifier) && peek_next().kind == TokenKind::Equal) {
            stmt.node = binding();
        } else if (is_keyword(peek().kind) && peek_next().kind == TokenKind::Equal) {
            throw keyword_as_name();
        } else {
            stmt.node = ExprStmt{expression()};
        }
        stmt.span = Span::cover(start, previous_);
        return stmt;
    }

    void expect_statement_end() {
        if (check(TokenKind::Newline) || check(TokenKind::Semicolon) || check(TokenKind::End)) return;
        throw error_here("a line break or `;` after the statement");
    }

    LetStmt binding() {
        const Token& name = advance();
        advance();  // =
        LetStmt let{name.text, name.span, nullptr};
        let.value = expression();
        return let;
    }

    FnStmt function_definition() {
        advance();  // fn
        const Token& name = expect_name("a function name after `fn`");
        FnStmt fn{name.text, name.span, {}, nullptr};
        const Token& open = expect(TokenKind::LeftParen, "`(` to start the parameter list");
        bool seen_default = false;
        std::unordered_map<std::string, std::size_t> declared;   // name: position in fn.params
        while (!check(TokenKind::RightParen)) {
            const Token& param = expect_name("a parameter name");
            if (auto [at, fresh] = declared.emplace(param.text, fn.params.size()); !fresh) {
                SyntaxError e = error_at(param.span, fmt::format("parameter `{}` is declared twice", param.text));
                e.diagnostic.notes.push_back(Diagnostic::note(fn.params[at->second].span, "first declared here"));
                throw e;
            }
            Param p{param.text, param.span, nullptr};
            if (check(TokenKind::Colon)) throw wrong_separator(param, "parameter defaults", TokenKind::Equal);
            if (match(TokenKind::Equal)) {
                p.default_value = expression();
                seen_default = true;
            } else if (seen_default) {
                throw error_at(param.span,
                               fmt::format("parameter `{}` needs a default value, because an "
                                           "earlier parameter has one",
                                           param.text));
            }
            fn.params.push_back(std::move(p));
            if (!match(TokenKind::Comma)) break;
        }
        if (!check(TokenKind::RightParen)) throw unclosed(open, ")");
        advance();
        expect(TokenKind::Equal, "`=` before the function body");
        fn.body = expression();
        return fn;
    }

    ParamStmt parameter() {
        advance();  // param
        const Token& name = advance();
        ParamStmt param{name.text, name.span, nullptr, {}, {}};
        if (check(TokenKind::Colon)) throw wrong_separator(name, "parameter defaults", TokenKind::Equal);
        expect(TokenKind::Equal, fmt::format("`=` and a default value after `param {}`", name.text));
        param.value = expression();
        while (match(TokenKind::Comma)) {
            const Token& option = expect(TokenKind::Identifier, "an option of `param`: min, max or choices");
            static const std::vector<std::string> kOptions{"min", "max", "choices"};
            if (std::find(kOptions.begin(), kOptions.end(), option.text) == kOptions.end())
                throw error_at(option.span, fmt::format("`param` has no option `{}` (its options are min, max "
                                                        "and choices){}",
                                                        option.text, did_you_mean(option.text, kOptions)));
            for (const NamedArg& earlier : param.options)
                if (earlier.name == option.text) {
                    SyntaxError e = error_at(option.span, fmt::format("option `{}` is given twice", option.text));
                    e.diagnostic.notes.push_back(Diagnostic::note(earlier.name_span, "first given here"));
                    throw e;
                }
            if (check(TokenKind::Equal)) throw wrong_separator(option, "`param` options", TokenKind::Colon);
            expect(TokenKind::Colon, fmt::format("`:` after `{}`", option.text));
            param.options.push_back({option.text, option.span, expression()});
        }
        param.description = line_comment_after(previous_.end);
        return param;
    }

    // The text of a `#` comment that follows `at` on its line, trimmed; "" if none.
    std::string line_comment_after(std::uint32_t at) const {
        std::string_view text = file_.text();
        std::size_t i = at;
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) ++i;
        if (i >= text.size() || text[i] != '#') return {};
        std::size_t end = text.find('\n', i);
        std::string_view comment = text.substr(i + 1, (end == std::string_view::npos ? text.size() : end) - i - 1);
        while (!comment.empty() && (comment.front() == ' ' || comment.front() == '\t')) comment.remove_prefix(1);
        while (!comment.empty() && (comment.back() == ' ' || comment.back() == '\t' || comment.back() == '\r'))
            comment.remove_suffix(1);
        return std::string(comment);
    }

    ImportStmt import_statement() {
        advance();  // import
        if (!check(TokenKind::String))
            throw error_here("a file name in quotes after `import`, as in import \"parts.imp\"");
        const Token& path = advance();
        return ImportStmt{path.text, path.span};
    }

    // ---- Expressions

    ExprPtr expression() { return binary(0); }

    ExprPtr binary(int min_precedence) {
        DepthGuard guard(*this);
        ExprPtr left = unary();
        bool left_is_comparison = false;
        while (auto info = binary_info(peek().kind)) {
            if (info->precedence < min_precedence) break;
            bool comparison = info->precedence == kComparisonPrecedence;
            if (comparison && left_is_comparison)
                throw error_at(peek().span,
                               "comparisons do not chain; write `a < b && b < c` instead");
            Span op_span = advance().span;
            ExprPtr right = binary(info->precedence + 1);
            Span span = Span::cover(left->span, right->span);
            const Expr* l = left.get();
            const Expr* r = right.get();
            left = make(span, BinaryExpr{info->op, op_span, std::move(left), std::move(right)}, {l, r});
            left_is_comparison = comparison;
        }
        return left;
    }

    ExprPtr unary() {
        if (check(TokenKind::Minus) || check(TokenKind::Bang)) {
            DepthGuard guard(*this);
            const Token& op = advance();
            UnaryOp kind = op.kind == TokenKind::Minus ? UnaryOp::Negate : UnaryOp::Not;
            Span op_span = op.span;
            ExprPtr operand = unary();
            Span span = Span::cover(op_span, operand->span);
            const Expr* o = operand.get();
            return make(span, UnaryExpr{kind, op_span, std::move(operand)}, {o});
        }
        return postfix();
    }

    ExprPtr postfix() {
        ExprPtr e = primary();
        while (true) {
            if (check(TokenKind::LeftParen)) {
                e = call(std::move(e), {}, false);
            } else if (check(TokenKind::LeftBracket)) {
                const Token& open = advance();
                ExprPtr index = expression();
                if (!check(TokenKind::RightBracket)) throw unclosed(open, "]");
                Span span = Span::cover(e->span, advance().span);
                const Expr* t = e.get();
                const Expr* i = index.get();
                e = make(span, IndexExpr{std::move(e), std::move(index)}, {t, i});
            } else if (check(TokenKind::Dot)) {
                advance();
                const Token& name = expect(TokenKind::Identifier, "a function name after `.`");
                if (!check(TokenKind::LeftParen))
                    throw error_here(fmt::format("`(` after `.{0}`: `a.{0}(b)` calls {0}(a, b)",
                                                 name.text));
                ExprPtr callee = make(name.span, NameRef{name.text}, {});
                std::vector<ExprPtr> receiver;
                receiver.push_back(std::move(e));
                e = call(std::move(callee), std::move(receiver), true);
            } else {
                return e;
            }
        }
    }

    // Parses `( args )` after a callee; `args` already holds a method receiver.
    ExprPtr call(ExprPtr callee, std::vector<ExprPtr> args, bool method) {
        Span start = method ? args.front()->span : callee->span;
        const Token& open = advance();
        std::vector<NamedArg> named;
        std::unordered_map<std::string, std::size_t> given;   // name: position in `named`
        while (!check(TokenKind::RightParen)) {
            if (check(TokenKind::Identifier) && peek_next().kind == TokenKind::Colon) {
                const Token& name = advance();
                advance();  // :
                if (auto [at, fresh] = given.emplace(name.text, named.size()); !fresh) {
                    SyntaxError e = error_at(name.span, fmt::format("argument `{}` is given twice", name.text));
                    e.diagnostic.notes.push_back(Diagnostic::note(named[at->second].name_span, "first given here"));
                    throw e;
                }
                named.push_back({name.text, name.span, expression()});
            } else if (check(TokenKind::Identifier) && peek_next().kind == TokenKind::Equal) {
                throw wrong_separator(advance(), "named arguments", TokenKind::Colon);
            } else {
                Span at = peek().span;
                ExprPtr value = expression();
                if (!named.empty())
                    throw error_at(Span::cover(at, value->span),
                                   "positional arguments must come before named arguments");
                args.push_back(std::move(value));
            }
            if (!match(TokenKind::Comma)) break;
        }
        if (!check(TokenKind::RightParen)) throw unclosed(open, ")");
        Span span = Span::cover(start, advance().span);
        std::uint32_t below = std::max(callee->height, max_height(args));
        for (const NamedArg& n : named) below = std::max(below, n.value->height);
        auto e = new_expr();
        e->span = span;
        e->node = CallExpr{std::move(callee), std::move(args), std::move(named), method};
        e->height = below + 1;
        check_height(*e);
        return e;
    }

    ExprPtr primary() {
        const Token& t = peek();
        switch (t.kind) {
        case TokenKind::Number: advance(); return make(t.span, NumberLiteral{t.number}, {});
        case TokenKind::String: advance(); return make(t.span, StringLiteral{t.text}, {});
        case TokenKind::True: advance(); return make(t.span, BoolLiteral{true}, {});
        case TokenKind::False: advance(); return make(t.span, BoolLiteral{false}, {});
        case TokenKind::Identifier:
            if (t.text == "quadric" && peek_next().kind == TokenKind::LeftBracket) return quadric();
            advance();
            return make(t.span, NameRef{t.text}, {});
        case TokenKind::LeftParen: return parenthesized();
        case TokenKind::LeftBracket: return vector();
        case TokenKind::If: return conditional();
        case TokenKind::Let: return let_expression();
        default: throw missing_expression();
        }
    }

    // Brackets and `if` need no depth guard of their own: each nests through
    // expression(), which has one.
    ExprPtr parenthesized() {
        const Token& open = advance();
        ExprPtr inner = expression();
        if (!check(TokenKind::RightParen)) throw unclosed(open, ")");
        inner->span = Span::cover(open.span, advance().span);
        return inner;
    }

    struct BracketList {
        std::vector<ExprPtr> items;
        Span span;
        bool comprehension = false;   // `[item for`: stopped at the `for`, span not set
    };

    // Parses `[a, b, ...]` after its `[` (a trailing comma is allowed). With
    // `comprehension`, `[item for ...` stops after the item, at the `for`.
    BracketList bracket_list(const Token& open, bool comprehension = false) {
        BracketList list;
        while (!check(TokenKind::RightBracket)) {
            list.items.push_back(expression());
            if (comprehension && list.items.size() == 1 && check(TokenKind::For)) {
                list.comprehension = true;
                return list;
            }
            if (!match(TokenKind::Comma)) break;
        }
        if (!check(TokenKind::RightBracket)) throw unclosed(open, "]");
        list.span = Span::cover(open.span, advance().span);
        return list;
    }

    ExprPtr vector() {
        const Token& open = advance();
        auto [items, span, is_comprehension] = bracket_list(open, true);
        if (is_comprehension) return comprehension(open, std::move(items.front()));
        std::uint32_t below = max_height(items);
        return node_above(span, VectorLiteral{std::move(items)}, below);
    }

    ExprPtr quadric() {
        Span keyword = advance().span;
        auto [items, span, is_comprehension] = bracket_list(advance());
        std::uint32_t below = max_height(items);
        return node_above(Span::cover(keyword, span), QuadricLiteral{std::move(items)}, below);
    }

    // After `[item`: the clauses `for NAME in SOURCE` and `if CONDITION`, then `]`.
    // Each clause counts as a level of nesting.
    ExprPtr comprehension(const Token& open, ExprPtr item) {
        Comprehension c{std::move(item), {}};
        std::size_t names = 0;   // bytes of the loop variables' names
        std::uint32_t below = c.item->height;
        while (check(TokenKind::For) || check(TokenKind::If)) {
            ComprehensionClause clause;
            if (match(TokenKind::For)) {
                const Token& name = expect_name("a name after `for`, as in `for i in range(8)`");
                clause.name = name.text;
                clause.name_span = name.span;
                names += heap_bytes(clause.name);
                expect(TokenKind::In, fmt::format("`in` after `for {}`, as in `for {} in range(8)`", name.text,
                                                  name.text));
                clause.expr = expression();
            } else {
                Span at = advance().span;   // if
                clause.expr = expression();
                if (check(TokenKind::Then))
                    throw error_at(Span::cover(at, peek().span),
                                   "an `if` after `for` keeps the items whose condition is true, and takes no "
                                   "`then`; for an item chosen by a condition, write `(if c then a else b)` "
                                   "before the first `for`");
            }
            below = std::max(below, clause.expr->height) + 1;
            c.clauses.push_back(std::move(clause));
        }
        if (!check(TokenKind::RightBracket)) throw unclosed(open, "]");
        Span span = Span::cover(open.span, advance().span);
        std::size_t payload = names + c.clauses.capacity() * sizeof(ComprehensionClause);
        return node_above(span, std::move(c), below, payload);
    }

    // let NAME = VALUE, ... in BODY. The body extends as far as possible, like `else`.
    ExprPtr let_expression() {
        Span start = advance().span;   // let
        LetExpr let;
        std::size_t names = 0;
        std::uint32_t below = 0;
        do {
            if (!let.bindings.empty() && check(TokenKind::In)) break;   // a trailing comma
            const Token& name = expect_name("a name to bind after `let`, as in `let r = 2 in sphere(r)`");
            for (const LocalBinding& earlier : let.bindings)
                if (earlier.name == name.text) {
                    SyntaxError e = error_at(name.span, fmt::format("`{}` is bound twice in this `let`", name.text));
                    e.diagnostic.notes.push_back(Diagnostic::note(earlier.name_span, "first bound here"));
                    throw e;
                }
            if (check(TokenKind::Colon)) throw wrong_separator(name, "`let` bindings", TokenKind::Equal);
            expect(TokenKind::Equal, fmt::format("`=` after `let {}`", name.text));
            LocalBinding binding{name.text, name.span, expression()};
            names += heap_bytes(binding.name);
            below = std::max(below, binding.value->height);
            let.bindings.push_back(std::move(binding));
        } while (match(TokenKind::Comma));
        expect(TokenKind::In, "`in` and the body of `let`, or `,` and another binding");
        let.body = expression();
        below = std::max(below, let.body->height);
        Span span = Span::cover(start, let.body->span);
        std::size_t payload = names + let.bindings.capacity() * sizeof(LocalBinding);
        return node_above(span, std::move(let), below, payload);
    }

    ExprPtr conditional() {
        Span start = advance().span;  // if
        ExprPtr condition = expression();
        expect(TokenKind::Then, "`then` after the condition of `if`");
        ExprPtr then_branch = expression();
        expect(TokenKind::Else, "`else`: every `if` needs both branches");
        ExprPtr else_branch = expression();
        Span span = Span::cover(start, else_branch->span);
        const Expr* c = condition.get();
        const Expr* a = then_branch.get();
        const Expr* b = else_branch.get();
        return make(span, IfExpr{std::move(condition), std::move(then_branch), std::move(else_branch)},
                    {c, a, b});
    }

    const SourceFile& file_;
    MemoryCharge token_memory_;    // released with the tokens, when parsing ends
    std::vector<Token> tokens_;
    MemoryCharge syntax_memory_;   // handed to the tree
    std::size_t pos_ = 0;
    Span previous_;
    TokenKind previous_kind_ = TokenKind::End;
    std::uint32_t depth_ = 0;
    std::vector<Diagnostic> errors_;
    bool incomplete_ = false;
};

}  // namespace

ParseResult parse_program(const SourceFile& file, FileId id) { return Parser(file, id).program(); }

ExpressionParseResult parse_expression(const SourceFile& file, FileId id) {
    return Parser(file, id).single_expression();
}

}  // namespace imp
