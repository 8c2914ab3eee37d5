// Fuzz target: the scanner and the parser, as a whole program and as one expression
// (`imp eval -e`), on any bytes. Also prints the AST, which walks every node, and
// renders the first diagnostic, which maps offsets to lines and columns.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "parse/ast_printer.hpp"
#include "parse/parser.hpp"
#include "scan/scanner.hpp"
#include "source/diagnostic.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    imp::SourceMap sources;
    imp::FileId id = sources.add("fuzz.imp", std::string(reinterpret_cast<const char*>(data), size));
    const imp::SourceFile& file = sources.file(id);

    imp::MemoryCharge token_memory;
    (void)imp::scan(file, id, token_memory);
    imp::ParseResult program = imp::parse_program(file, id);
    std::ostringstream out;
    out << imp::print_ast(*program.program);
    if (!program.errors.empty()) imp::render_diagnostic(out, sources, program.errors.front());

    imp::ExpressionParseResult expression = imp::parse_expression(file, id);
    if (expression.expr) out << imp::print_ast(*expression.expr);
    return 0;
}
