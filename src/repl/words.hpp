#pragma once
// Small text helpers for the REPL's command lines.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/text.hpp"

namespace imp {

// The lines of one input, with their line breaks put back.
std::string join_lines(const std::vector<std::string>& lines);

// ":at a 1 0 0" -> (":at", "a 1 0 0"), the rest trimmed.
std::pair<std::string_view, std::string_view> split_first_word(std::string_view text);

// Words separated by spaces; "double" or 'single' quotes keep spaces in a word
// (file names), and are removed.
std::vector<std::string> split_words(std::string_view text);

// The arguments of :at: a shape expression, then a point written either as three
// words (x y z, each an expression without spaces) or as one bracketed vector at the
// end. `point` has three items or one (the vector); both parts are empty when the
// text has neither form.
struct PointSplit {
    std::string shape;
    std::vector<std::string> point;
};
PointSplit split_point(std::string_view text);

// The arguments of :mesh: a shape expression (spaces allowed), then an optional file
// name (a quoted last word, or one such as out.glb: NAME.EXT is no expression), then
// options, from the first word outside brackets that starts with "--", or with "-"
// and a letter (so a minus sign in the expression wants a space after it). `file` is
// empty when none was given.
struct MeshSplit {
    std::string shape;
    std::string file;
    std::vector<std::string> options;
};
MeshSplit split_mesh(std::string_view text);

}  // namespace imp
