#pragma once
// Tokens of the imp language.

#include <string>
#include <string_view>

#include "source/source.hpp"

namespace imp {

enum class TokenKind {
    Number, String, Identifier,
    // Keywords (true and false are literals but scanned as keywords)
    Fn, Import, If, Then, Else, True, False, Let, In, For,
    // Brackets and punctuation
    LeftParen, RightParen, LeftBracket, RightBracket, Comma, Dot, Colon, Semicolon, Equal,
    // Operators
    Plus, PlusPlus, Minus, Star, Slash, Percent, Amp, Pipe, Bang, AmpAmp, PipePipe,
    EqualEqual, BangEqual, Less, LessEqual, Greater, GreaterEqual,
    // Structure
    Newline, End, Error,
};

struct Token {
    TokenKind kind = TokenKind::End;
    Span span;
    // Identifier: the name; String: the value with escapes resolved; Error: the message.
    std::string text;
    double number = 0.0;
    // A newline that does not end a statement: inside brackets, or after a binary
    // operator. The parser skips these; error recovery uses them.
    bool soft = false;
};

// How a token kind is named in messages: "`)`", "a number", "end of file".
std::string_view token_kind_name(TokenKind kind);
// How a particular token is named in "found ..." messages: "`)`", "number `12`".
std::string describe_token(const Token& token);
// Binary operators and other tokens after which a line break continues the statement.
bool continues_line(TokenKind kind);
// Keywords that never start a statement: a line that begins with one continues the
// statement before it (`else` under `then`, `in` under the bindings of `let`).
bool continues_previous_line(TokenKind kind);

}  // namespace imp
