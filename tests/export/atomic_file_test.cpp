#include "export/atomic_file.hpp"

#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "export/export_error.hpp"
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
    EXPECT_THROW(write_file_atomically(dir / "out.glb", "data"), ExportError);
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
    } catch (const ExportError& e) {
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
    } catch (const ExportError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write '" + (dir / "out.glb").string() + "': Is a directory");
    }
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.glb"}));
    EXPECT_EQ(test::read_file(dir / "out.glb" / "keep"), "kept");
}

TEST(AtomicFile, RejectsAPathWithoutAFileName) {
    TempDir dir;
    EXPECT_THROW(write_file_atomically(dir.path() / "", "data"), ExportError);
    EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace imp
