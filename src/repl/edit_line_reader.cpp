#include "repl/edit_line_reader.hpp"

#include <histedit.h>
#include <pthread.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>

#include "repl/history_file.hpp"

namespace imp {

namespace {

// Set by the SIGINT handler while a line is being read. libedit's read then fails
// with EINTR (the handler is installed without SA_RESTART), and el_gets returns.
volatile sig_atomic_t g_interrupted = 0;
// The thread reading. The signal may land on another thread (imp runs its work on a
// thread with a large stack while main waits), whose read would not be interrupted,
// so the handler passes it on.
pthread_t g_reader;

void on_interrupt(int) {
    if (!pthread_equal(pthread_self(), g_reader)) {
        pthread_kill(g_reader, SIGINT);
        return;
    }
    g_interrupted = 1;
}

// Installs the handler for the duration of one read, restoring the previous one
// after, so that Ctrl-C during a long evaluation still stops the program.
class InterruptScope {
public:
    InterruptScope() {
        g_interrupted = 0;
        g_reader = pthread_self();
        struct sigaction action {};
        action.sa_handler = on_interrupt;
        sigemptyset(&action.sa_mask);
        action.sa_flags = 0;   // no SA_RESTART: the read must be interrupted
        sigaction(SIGINT, &action, &previous_);
    }
    ~InterruptScope() { sigaction(SIGINT, &previous_, nullptr); }
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

private:
    struct sigaction previous_ {};
};

int terminal_width() {
    winsize size{};
    if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
    return 80;
}

}  // namespace

EditLineReader::EditLineReader(const char* program, Completer completer,
                               std::optional<std::filesystem::path> history_file)
    : completer_(std::move(completer)), history_file_(std::move(history_file)) {
    HistEvent event;
    history_ = history_init();
    history(history_, &event, H_SETSIZE, static_cast<int>(kHistorySize));
    history(history_, &event, H_SETUNIQUE, 1);   // no runs of the same entry
    if (history_file_) history(history_, &event, H_LOAD, history_file_->c_str());

    el_ = el_init(program, stdin, stdout, stderr);
    el_set(el_, EL_CLIENTDATA, this);
    el_set(el_, EL_EDITOR, "emacs");
    el_set(el_, EL_PROMPT, &EditLineReader::prompt_of);
    el_set(el_, EL_HIST, history, history_);
    el_source(el_, nullptr);   // the user's ~/.editrc, if any
    // After the user's settings, which may choose another keymap (`bind -v`).
    // The wide call keeps pointers to these literals; the narrow el_set would copy them
    // into wide strings that el_end never frees.
    el_wset(el_, EL_ADDFN, L"imp-complete", L"complete a name, command or file", &EditLineReader::complete);
    el_set(el_, EL_BIND, "^I", "imp-complete", nullptr);
}

EditLineReader::~EditLineReader() {
    if (el_) el_end(el_);
    if (history_) history_end(history_);
}

char* EditLineReader::prompt_of(editline* el) {
    void* data = nullptr;
    el_get(el, EL_CLIENTDATA, &data);
    return static_cast<EditLineReader*>(data)->prompt_.data();
}

ReadResult EditLineReader::read_line(std::string_view prompt) {
    prompt_ = std::string(prompt);
    el_resize(el_);   // the window may have changed size since the last line
    int count = 0;
    const char* line = nullptr;
    {
        InterruptScope scope;
        line = el_gets(el_, &count);
    }
    if (!line || count <= 0) {
        if (g_interrupted) {
            g_interrupted = 0;
            el_reset(el_);
            std::fputs("\n", stdout);
            std::fflush(stdout);
            return {ReadStatus::Interrupted, ""};
        }
        // Ctrl-D on an empty line: end the prompt's line so the shell starts clean.
        std::fputs("\n", stdout);
        std::fflush(stdout);
        return {ReadStatus::EndOfInput, ""};
    }
    std::string text(line, static_cast<std::size_t>(count));
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return {ReadStatus::Line, std::move(text)};
}

void EditLineReader::remember(std::string_view entry) {
    if (entry.empty()) return;
    HistEvent event;
    std::string text(entry);
    history(history_, &event, H_ENTER, text.c_str());
    if (history_file_) history(history_, &event, H_SAVE, history_file_->c_str());
}

unsigned char EditLineReader::complete(editline* el, int /*key*/) {
    void* data = nullptr;
    el_get(el, EL_CLIENTDATA, &data);
    return static_cast<EditLineReader*>(data)->complete_here(el);
}

unsigned char EditLineReader::complete_here(editline* el) {
    const LineInfo* info = el_line(el);
    std::string_view before(info->buffer, static_cast<std::size_t>(info->cursor - info->buffer));
    Completion completion = completer_(before);
    if (completion.candidates.empty()) return CC_ERROR;
    std::string_view word = before.substr(std::min(completion.start, before.size()));
    std::string prefix = common_prefix(completion.candidates);
    if (prefix.size() > word.size() && prefix.starts_with(word)) {
        std::string rest = prefix.substr(word.size());
        el_insertstr(el, rest.c_str());
        return CC_REFRESH;
    }
    if (completion.candidates.size() == 1) return CC_NORM;
    list_candidates(completion.candidates);
    return CC_REDISPLAY;
}

// The candidates in columns under the line being edited, like a shell does.
void EditLineReader::list_candidates(const std::vector<std::string>& candidates) {
    std::size_t widest = 0;
    for (const std::string& c : candidates) widest = std::max(widest, c.size());
    std::size_t column = widest + 2;
    std::size_t per_row = std::max<std::size_t>(1, static_cast<std::size_t>(terminal_width()) / column);
    std::size_t rows = (candidates.size() + per_row - 1) / per_row;
    std::fputs("\n", stdout);
    for (std::size_t r = 0; r < rows; ++r) {
        std::string line;
        for (std::size_t k = r; k < candidates.size(); k += rows) {
            std::string cell = candidates[k];
            if (k + rows < candidates.size()) cell.resize(column, ' ');
            line += cell;
        }
        std::fputs(line.c_str(), stdout);
        std::fputs("\n", stdout);
    }
    std::fflush(stdout);
}

}  // namespace imp
