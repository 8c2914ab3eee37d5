#include "export/atomic_file.hpp"

#include <csignal>
#include <filesystem>
#include <stdexcept>

#include <sys/resource.h>
#include <sys/stat.h>

#include <gtest/gtest.h>

#include "base/user_error.hpp"
#include "sample_meshes.hpp"

namespace imp {
namespace {

using test::TempDir;

TEST(AtomicFile, WritesTheBytesAndLeavesNothingElse) {
    TempDir dir;
    write_file_atomically(dir / "a.bin", std::string_view("hello\0world", 11));
    EXPECT_EQ(test::read_file(dir / "a.bin"), std::string("hello\0world", 11));
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.bin"}));
}

TEST(AtomicFile, ReplacesAnExistingFile) {
    TempDir dir;
    test::write_text(dir / "a.txt", "old contents, longer than the new");
    write_file_atomically(dir / "a.txt", "new");
    EXPECT_EQ(test::read_file(dir / "a.txt"), "new");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.txt"}));
}

TEST(AtomicFile, ReplacingKeepsRenameSemanticsForLinks) {
    // The new file takes the name: another hard link keeps the old contents, and a
    // symbolic link is replaced, not followed.
    TempDir dir;
    test::write_text(dir / "a.txt", "old");
    std::filesystem::create_hard_link(dir / "a.txt", dir / "b.txt");
    test::write_text(dir / "target.txt", "pointed at");
    std::filesystem::create_symlink("target.txt", dir / "link.txt");
    write_file_atomically(dir / "a.txt", "new a");
    write_file_atomically(dir / "link.txt", "new link");
    EXPECT_EQ(test::read_file(dir / "a.txt"), "new a");
    EXPECT_EQ(test::read_file(dir / "b.txt"), "old");
    EXPECT_FALSE(std::filesystem::is_symlink(dir / "link.txt"));
    EXPECT_EQ(test::read_file(dir / "link.txt"), "new link");
    EXPECT_EQ(test::read_file(dir / "target.txt"), "pointed at");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.txt", "b.txt", "link.txt", "target.txt"}));
}

TEST(AtomicFile, ADirectoryInTheWayIsAnErrorAndStaysAsItWas) {
    TempDir dir;
    std::filesystem::create_directory(dir / "out.glb");
    test::write_text(dir / "out.glb" / "inside", "kept");
    EXPECT_THROW(write_file_atomically(dir / "out.glb", "data"), UserError);
    EXPECT_TRUE(std::filesystem::is_directory(dir / "out.glb"));
    EXPECT_EQ(test::read_file(dir / "out.glb" / "inside"), "kept");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.glb"}));
}

TEST(AtomicFile, MissingDirectoryGivesAClearErrorAndNoFile) {
    TempDir dir;
    const auto target = dir / "no-such-dir" / "x.glb";
    try {
        write_file_atomically(target, "data");
        FAIL() << "expected an error";
    } catch (const UserError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write '" + target.string() + "': No such file or directory");
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, FailureMidWriteLeavesNoFileBehind) {
    TempDir dir;
    auto produce = [](const ByteSink& sink) {
        sink("the first half of a file, ");
        throw std::runtime_error("simulated failure");
    };
    EXPECT_THROW(
        {
            try {
                write_file_atomically(dir / "x.glb", produce);
            } catch (const std::runtime_error& e) {
                EXPECT_STREQ(e.what(), "simulated failure");   // passed on unchanged
                throw;
            }
        },
        std::runtime_error);
    EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, FailureMidWriteKeepsAnExistingFileIntact) {
    TempDir dir;
    test::write_text(dir / "x.glb", "precious");
    auto produce = [](const ByteSink& sink) {
        sink("garbage");
        throw std::runtime_error("simulated failure");
    };
    EXPECT_THROW(write_file_atomically(dir / "x.glb", produce), std::runtime_error);
    EXPECT_EQ(test::read_file(dir / "x.glb"), "precious");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"x.glb"}));
}

TEST(AtomicFile, FailingRenameRemovesTheTemporary) {
    // The bytes reach the temporary file; only the final rename fails, because the
    // target is a directory (that is not empty, so it cannot be replaced).
    TempDir dir;
    std::filesystem::create_directory(dir / "out.glb");
    test::write_text(dir / "out.glb" / "keep", "kept");
    try {
        write_file_atomically(dir / "out.glb", "data");
        FAIL() << "expected an error";
    } catch (const UserError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write '" + (dir / "out.glb").string() + "': Is a directory");
    }
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.glb"}));
    EXPECT_EQ(test::read_file(dir / "out.glb" / "keep"), "kept");
}

mode_t mode_of(const std::filesystem::path& path) {
    struct stat st {};
    EXPECT_EQ(::stat(path.c_str(), &st), 0);
    return st.st_mode & 07777;
}

TEST(AtomicFile, ReplacingKeepsTheFilesPermissions) {
    TempDir dir;
    test::write_text(dir / "a.txt", "old");
    std::filesystem::permissions(dir / "a.txt", std::filesystem::perms(0600));
    write_file_atomically(dir / "a.txt", "new");
    EXPECT_EQ(mode_of(dir / "a.txt"), 0600u);
    std::filesystem::permissions(dir / "a.txt", std::filesystem::perms(0751));
    write_file_atomically(dir / "a.txt", "newer");
    EXPECT_EQ(mode_of(dir / "a.txt"), 0751u);
    EXPECT_EQ(test::read_file(dir / "a.txt"), "newer");
}

TEST(AtomicFile, AReadOnlyFileIsRefusedUnlessReplacingItIsAsked) {
    TempDir dir;
    test::write_text(dir / "a.txt", "kept");
    std::filesystem::permissions(dir / "a.txt", std::filesystem::perms(0444));
    try {
        write_file_atomically(dir / "a.txt", "new");
        FAIL() << "expected an error";
    } catch (const UserError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot write '" + (dir / "a.txt").string() + "': the file is read-only (--force replaces it)");
    }
    EXPECT_EQ(test::read_file(dir / "a.txt"), "kept");
    write_file_atomically(dir / "a.txt", "new", {.replace_read_only = true});
    EXPECT_EQ(test::read_file(dir / "a.txt"), "new");
    EXPECT_EQ(mode_of(dir / "a.txt"), 0444u);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.txt"}));
}

TEST(AtomicFile, TheLongestFileNameTheSystemAllowsWorks) {
    TempDir dir;
    const std::string name = std::string(251, 'n') + ".glb";   // NAME_MAX, 255
    write_file_atomically(dir / name, "data");
    EXPECT_EQ(test::read_file(dir / name), "data");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{name}));
}

TEST(AtomicFile, TheFileSizeLimitIsAnErrorNamingEfbigAndKeepsTheOldFile) {
    TempDir dir;
    test::write_text(dir / "x.glb", "precious");
    struct rlimit old {};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    struct rlimit small = old;
    small.rlim_cur = 4096;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message;
    try {
        write_file_atomically(dir / "x.glb", std::string(10000, 'x'));
    } catch (const UserError& e) {
        message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    EXPECT_EQ(message, "cannot write '" + (dir / "x.glb").string() +
                           "': File too large (EFBIG: over the file size limit)");
    EXPECT_EQ(test::read_file(dir / "x.glb"), "precious");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"x.glb"}));
}

// The process ends by the signal, as it would without the handler, and the
// temporary is gone; the old file is intact.
void expect_signal_mid_write_leaves_no_temporary(int signal_number) {
    TempDir dir;
    test::write_text(dir / "x.glb", "precious");
    auto produce = [signal_number](const ByteSink& sink) {
        sink("the first half of a file, ");
        ::raise(signal_number);
        sink("never written");
    };
    EXPECT_EXIT(write_file_atomically(dir / "x.glb", produce), testing::KilledBySignal(signal_number), "");
    EXPECT_EQ(test::read_file(dir / "x.glb"), "precious");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"x.glb"}));
}

TEST(AtomicFileDeathTest, SigintMidWriteRemovesTheTemporary) { expect_signal_mid_write_leaves_no_temporary(SIGINT); }
TEST(AtomicFileDeathTest, SigtermMidWriteRemovesTheTemporary) { expect_signal_mid_write_leaves_no_temporary(SIGTERM); }
TEST(AtomicFileDeathTest, SighupMidWriteRemovesTheTemporary) { expect_signal_mid_write_leaves_no_temporary(SIGHUP); }

TEST(AtomicFileDeathTest, SigkillMidWriteLeavesOnlyAPlainlyNamedTemporary) {
    TempDir dir;
    auto produce = [](const ByteSink& sink) {
        sink("part");
        ::raise(SIGKILL);
    };
    EXPECT_EXIT(write_file_atomically(dir / "x.glb", produce), testing::KilledBySignal(SIGKILL), "");
    const auto left = dir.entries();
    ASSERT_EQ(left.size(), 1u);
    EXPECT_TRUE(left[0].starts_with(".imp-") && left[0].ends_with(".tmp")) << left[0];
}

TEST(AtomicFile, SignalsAreHandledAsBeforeOnceTheFileIsWritten) {
    struct sigaction before {};
    ::sigaction(SIGTERM, nullptr, &before);
    TempDir dir;
    write_file_atomically(dir / "x.glb", "data");
    struct sigaction after {};
    ::sigaction(SIGTERM, nullptr, &after);
    EXPECT_EQ(after.sa_handler, before.sa_handler);
}

TEST(AtomicFile, RejectsAPathWithoutAFileName) {
    TempDir dir;
    EXPECT_THROW(write_file_atomically(dir.path() / "", "data"), UserError);
    EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace imp
