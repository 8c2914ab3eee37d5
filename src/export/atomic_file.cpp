#include "export/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <optional>
#include <string>

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/user_error.hpp"
#include "export/interrupt_cleanup.hpp"

namespace imp {

namespace {

UserError write_error(const std::filesystem::path& target, int error_number) {
    std::string why = std::strerror(error_number);
    // A full disk or the file size limit: named, since the plain sentences are vague.
    if (error_number == EFBIG) why += " (EFBIG: over the file size limit)";
    if (error_number == ENOSPC) why += " (ENOSPC)";
    if (error_number == EDQUOT) why += " (EDQUOT: over the disk quota)";
    return UserError("cannot write '" + target.string() + "': " + why);
}

// An existing regular file at the target: its permissions, which the new file takes.
// Refuses one that nobody may write to, unless told to replace it.
std::optional<mode_t> existing_mode(const std::filesystem::path& target, const AtomicWriteOptions& options) {
    struct stat existing {};
    if (::lstat(target.c_str(), &existing) != 0 || !S_ISREG(existing.st_mode)) return std::nullopt;
    const mode_t mode = existing.st_mode & 07777;
    if ((mode & 0222) == 0 && !options.replace_read_only)
        throw UserError("cannot write '" + target.string() + "': the file is read-only (--force replaces it)");
    return mode;
}

// An open temporary file that removes itself unless committed.
class TemporaryFile {
public:
    TemporaryFile(const std::filesystem::path& target, const AtomicWriteOptions& options) : target_(target) {
        const std::optional<mode_t> mode = existing_mode(target, options);
        const std::filesystem::path dir =
            target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
        static std::atomic<unsigned> counter{0};
        for (int attempt = 0; attempt < 100; ++attempt) {
            // Short whatever the target's name, so that any name the system allows
            // works; plainly imp's, for anyone who finds one left by a killed process.
            path_ = dir / (".imp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".tmp");
            cleanup_.emplace(path_);
            // 0666 so the umask decides, as for any new file.
            fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (fd_ >= 0) break;
            cleanup_.reset();
            if (errno != EEXIST) throw write_error(target_, errno);
        }
        if (fd_ < 0) throw write_error(target_, EEXIST);
        if (mode && ::fchmod(fd_, *mode) != 0) throw write_error(target_, errno);
    }

    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

    ~TemporaryFile() {
        if (fd_ >= 0) ::close(fd_);
        if (!committed_) ::unlink(path_.c_str());
        if (cleanup_) cleanup_->release();
    }

    void write(std::string_view bytes) {
        while (!bytes.empty()) {
            const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
            if (n < 0) {
                if (errno == EINTR) continue;
                throw write_error(target_, errno);
            }
            bytes.remove_prefix(static_cast<std::size_t>(n));
        }
    }

    // Closes and puts the file in the target's place. No fsync: the switch is atomic
    // for every reader without it, and waiting for the disk (tens of MB per second
    // here) would cost more than meshing; a crash of the machine itself may lose the
    // file.
    void commit() {
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) throw write_error(target_, errno);
        if (swap_with_existing_target()) return;
        if (::rename(path_.c_str(), target_.c_str()) != 0) throw write_error(target_, errno);
        committed_ = true;
    }

private:
    // Over an existing regular file, the names are swapped and the old file, now under
    // the temporary name, is removed. A rename over it would do the same for readers,
    // but ext4 then allocates and starts writing the new file's blocks before the
    // rename returns, which takes longer than writing the file did. False where
    // there is nothing to swap with, or the file system cannot swap.
    bool swap_with_existing_target() {
        struct stat existing {};
        if (::lstat(target_.c_str(), &existing) != 0 || !S_ISREG(existing.st_mode)) return false;
        if (::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) return false;
        if (::unlink(path_.c_str()) != 0 && errno == EISDIR) {
            // A directory took the target's place meanwhile: give it its name back, and
            // let rename report the error.
            ::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE);
            return false;
        }
        committed_ = true;   // should unlinking the old file fail, it is only a stray temporary
        return true;
    }

    std::filesystem::path target_;
    std::filesystem::path path_;
    int fd_ = -1;
    bool committed_ = false;
    std::optional<InterruptCleanup> cleanup_;
};

}  // namespace

void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(const ByteSink&)>& produce, const AtomicWriteOptions& options) {
    if (!target.has_filename()) {
        throw UserError("cannot write '" + target.string() + "': not a file name");
    }
    TemporaryFile file(target, options);
    produce([&file](std::string_view bytes) { file.write(bytes); });
    file.commit();
}

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes,
                           const AtomicWriteOptions& options) {
    write_file_atomically(target, [bytes](const ByteSink& sink) { sink(bytes); }, options);
}

}  // namespace imp
