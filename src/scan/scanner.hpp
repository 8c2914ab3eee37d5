#pragma once
// The scanner turns one source file into tokens. It never fails: problems become
// Error tokens (the parser reports them), so one run can show every mistake.
//
// Line breaks become Newline tokens. A newline is soft (it does not end the
// statement) while a bracket is open or when the line ends with a binary operator.
// A line that begins with `then`, `else` or `in` continues the statement above it too.
// One exception keeps a forgotten `)` from swallowing the rest of the file: a line
// that starts in column 1 with `fn`, `import`, `param name` or `name =` always begins
// a new statement, since none of those can continue an expression.

#include <string_view>
#include <vector>

#include "base/memory_budget.hpp"
#include "base/text.hpp"
#include "scan/token.hpp"
#include "source/source.hpp"

namespace imp {

// The last token is always End. The list's memory is charged to `memory` (the
// memory budget, base/memory_budget.hpp); where the budget runs out, an Error token
// says so and the rest of the file is not read.
std::vector<Token> scan(const SourceFile& file, FileId id, MemoryCharge& memory);

// The keywords (`fn`, `if`, `let`, ...), sorted: words that cannot be names.
std::vector<std::string_view> keyword_names();

// Names follow base/text.hpp's is_name_start, is_name_char and is_name.

}  // namespace imp
