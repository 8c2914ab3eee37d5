#pragma once
// A diagnostic is an error, warning or note tied to a span. Rendering follows one format:
//
//   shapes.imp:3:5: error: unknown name `sphre`; did you mean `sphere`?
//       3 | a = sphre(1)
//         |     ^^^^^
//
// Notes follow their error, each with its own location. A warning reads the same,
// with `warning:` for `error:`; it reports something legal but likely unintended.

#include <iosfwd>
#include <string>
#include <vector>

#include "source/source.hpp"

namespace imp {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
    Severity severity = Severity::Error;
    Span span;                       // may have no file (then no location is printed)
    std::string message;
    bool show_source = true;         // print the source line and underline
    std::vector<Diagnostic> notes;   // printed after this one, in order

    static Diagnostic error(Span span, std::string message);
    static Diagnostic warning(Span span, std::string message);
    static Diagnostic note(Span span, std::string message, bool show_source = true);
};

// How a diagnostic is drawn: plain text, or with a terminal's colours (the label bold
// in red, magenta or cyan, the location bold, the underline green), as compilers do.
struct DiagnosticStyle {
    bool colour = false;
};

void render_diagnostic(std::ostream& out, const SourceMap& sources, const Diagnostic& d,
                       DiagnosticStyle style = {});
std::string render_diagnostic(const SourceMap& sources, const Diagnostic& d, DiagnosticStyle style = {});

// "file:line:col" for a span (or just the file name when it has no position).
std::string describe_location(const SourceMap& sources, Span span);

}  // namespace imp
