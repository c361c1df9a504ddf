#include "palpate/core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "palpate/core/input_error.hpp"
#include "../support/scratch_dir.hpp"

namespace palpate::core {
namespace {

using palpate::testing::fresh_dir;

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(AtomicFile, WritesCompleteFile) {
  const auto dir = fresh_dir("atomic_ok");
  write_file_atomically(dir / "a.txt", [](std::ostream& out) { out << "hello"; });
  EXPECT_EQ(slurp(dir / "a.txt"), "hello");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
}

TEST(AtomicFile, FailedWriteLeavesOldFileAndNoTemporary) {
  const auto dir = fresh_dir("atomic_fail");
  write_file_atomically(dir / "a.txt", [](std::ostream& out) { out << "old"; });
  EXPECT_THROW(write_file_atomically(dir / "a.txt",
                                     [](std::ostream& out) {
                                       out << "partial";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(slurp(dir / "a.txt"), "old");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
}

TEST(AtomicFile, MissingDirectoryIsInputError) {
  const auto dir = fresh_dir("atomic_nodir");
  try {
    write_file_atomically(dir / "missing" / "a.txt", [](std::ostream& out) { out << "x"; });
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
  }
}

}  // namespace
}  // namespace palpate::core
