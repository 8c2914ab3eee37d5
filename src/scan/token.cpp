#include "scan/token.hpp"

#include <fmt/format.h>

namespace imp {

std::string_view token_kind_name(TokenKind kind) {
    switch (kind) {
    case TokenKind::Number: return "a number";
    case TokenKind::String: return "a string";
    case TokenKind::Identifier: return "a name";
    case TokenKind::Fn: return "`fn`";
    case TokenKind::Import: return "`import`";
    case TokenKind::If: return "`if`";
    case TokenKind::Then: return "`then`";
    case TokenKind::Else: return "`else`";
    case TokenKind::True: return "`true`";
    case TokenKind::False: return "`false`";
    case TokenKind::Let: return "`let`";
    case TokenKind::In: return "`in`";
    case TokenKind::For: return "`for`";
    case TokenKind::LeftParen: return "`(`";
    case TokenKind::RightParen: return "`)`";
    case TokenKind::LeftBracket: return "`[`";
    case TokenKind::RightBracket: return "`]`";
    case TokenKind::Comma: return "`,`";
    case TokenKind::Dot: return "`.`";
    case TokenKind::Colon: return "`:`";
    case TokenKind::Semicolon: return "`;`";
    case TokenKind::Equal: return "`=`";
    case TokenKind::Plus: return "`+`";
    case TokenKind::PlusPlus: return "`++`";
    case TokenKind::Minus: return "`-`";
    case TokenKind::Star: return "`*`";
    case TokenKind::Slash: return "`/`";
    case TokenKind::Percent: return "`%`";
    case TokenKind::Amp: return "`&`";
    case TokenKind::Pipe: return "`|`";
    case TokenKind::Bang: return "`!`";
    case TokenKind::AmpAmp: return "`&&`";
    case TokenKind::PipePipe: return "`||`";
    case TokenKind::EqualEqual: return "`==`";
    case TokenKind::BangEqual: return "`!=`";
    case TokenKind::Less: return "`<`";
    case TokenKind::LessEqual: return "`<=`";
    case TokenKind::Greater: return "`>`";
    case TokenKind::GreaterEqual: return "`>=`";
    case TokenKind::Newline: return "a line break";
    case TokenKind::End: return "end of file";
    case TokenKind::Error: return "an invalid token";
    }
    return "a token";
}

std::string describe_token(const Token& token) {
    switch (token.kind) {
    case TokenKind::Identifier: return fmt::format("name `{}`", token.text);
    case TokenKind::Number: return "a number";
    case TokenKind::String: return "a string";
    default: return std::string(token_kind_name(token.kind));
    }
}

bool continues_line(TokenKind kind) {
    switch (kind) {
    case TokenKind::Plus: case TokenKind::PlusPlus: case TokenKind::Minus: case TokenKind::Star: case TokenKind::Slash:
    case TokenKind::Percent: case TokenKind::Amp: case TokenKind::Pipe:
    case TokenKind::AmpAmp: case TokenKind::PipePipe: case TokenKind::EqualEqual:
    case TokenKind::BangEqual: case TokenKind::Less: case TokenKind::LessEqual:
    case TokenKind::Greater: case TokenKind::GreaterEqual:
    // Not binary operators, but a statement plainly cannot end after them either.
    case TokenKind::Equal: case TokenKind::Comma: case TokenKind::Then: case TokenKind::Else:
    case TokenKind::Let: case TokenKind::In: case TokenKind::For:
        return true;
    default: return false;
    }
}

bool continues_previous_line(TokenKind kind) {
    return kind == TokenKind::Then || kind == TokenKind::Else || kind == TokenKind::In;
}

}  // namespace imp
