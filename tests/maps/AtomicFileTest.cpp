#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "TempDir.h"
#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"

using namespace ompl_dqn::maps;

namespace {
std::string contents(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(AtomicFile, ReplacesTheFileWholeAndLeavesNoTemporary) {
  TempDir dir;
  const std::string file = dir.write("out.txt", "old");
  writeFileAtomically(file, [](std::ostream& out) { out << "new contents"; });
  EXPECT_EQ(contents(file), "new contents");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(std::filesystem::path(file).parent_path()),
                          std::filesystem::directory_iterator{}),
            1);
}

TEST(AtomicFile, AFailingWriterLeavesTheOldFile) {
  TempDir dir;
  const std::string file = dir.write("out.txt", "old");
  EXPECT_THROW(writeFileAtomically(file,
                                   [](std::ostream& out) {
                                     out << "partial";
                                     throw std::runtime_error("writer failed");
                                   }),
               std::runtime_error);
  EXPECT_EQ(contents(file), "old");
}

// A write the system refuses gives the system's reason, not a guess: a file-size limit stands in for a full
// disk (both fail write(2) with their own errno).
TEST(AtomicFile, ARefusedWriteNamesTheFileAndTheSystemsReason) {
  TempDir dir;
  const std::string file = dir.write("big.bin", "old");
  rlimit before{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &before), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = before;
  small.rlim_cur = 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    writeFileAtomically(file, [](std::ostream& out) { out << std::string(4096, 'x'); });
  } catch (const FileError& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, previous);
  EXPECT_NE(message.find("big.bin"), std::string::npos) << message;
  EXPECT_NE(message.find("write failed: File too large"), std::string::npos) << message;
  EXPECT_EQ(contents(file), "old");
  EXPECT_FALSE(std::filesystem::exists(file + ".tmp." + std::to_string(::getpid())));
}

TEST(AtomicFile, AMissingDirectoryIsNamed) {
  TempDir dir;
  try {
    writeFileAtomically(dir.file("none/out.txt"), [](std::ostream& out) { out << "x"; });
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create temporary file: No such file or directory"),
              std::string::npos)
        << e.what();
  }
}
