#pragma once
// Lines typed at a terminal, edited with libedit (BSD-licensed): emacs keys, history
// kept in a file and recalled with the arrow keys, and Tab completion through a
// callback. Ctrl-C abandons the line being typed (ReadStatus::Interrupted), and
// Ctrl-D on an empty line ends the input.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "repl/completion.hpp"
#include "repl/line_reader.hpp"

struct editline;
struct history;

namespace imp {

class EditLineReader final : public LineReader {
public:
    // Given the text before the cursor: the word being typed and what it may become.
    using Completer = std::function<Completion(std::string_view before_cursor)>;

    // `history_file`: where history is loaded from and saved to after every entry;
    // none keeps history for this run only.
    EditLineReader(const char* program, Completer completer,
                   std::optional<std::filesystem::path> history_file);
    ~EditLineReader() override;
    EditLineReader(const EditLineReader&) = delete;
    EditLineReader& operator=(const EditLineReader&) = delete;

    ReadResult read_line(std::string_view prompt) override;
    void remember(std::string_view entry) override;
    bool interactive() const override { return true; }

private:
    static char* prompt_of(editline* el);
    static unsigned char complete(editline* el, int key);
    unsigned char complete_here(editline* el);
    void list_candidates(const std::vector<std::string>& candidates);

    editline* el_ = nullptr;
    history* history_ = nullptr;
    Completer completer_;
    std::optional<std::filesystem::path> history_file_;
    std::string prompt_;
};

}  // namespace imp
