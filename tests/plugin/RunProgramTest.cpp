#include <gtest/gtest.h>

#include <filesystem>

#include "../maps/TempDir.h"
#include "ompl_dqn/plugin/GridBenchmark.h"
#include "ompl_dqn/plugin/RunProgram.h"

using namespace ompl_dqn;

TEST(RunProgram, QuotesAndSemicolonsInAnArgumentReachNoShell) {
  TempDir dir;
  const std::string pwned = dir.file("PWNED");
  const std::string hostile = dir.file("r'; touch " + pwned + "; echo '");
  const plugin::ProgramResult r = plugin::runProgram("ls", {hostile});
  EXPECT_EQ(r.exitCode, 2);  // ls: no such file, named verbatim
  EXPECT_FALSE(r.succeeded());
  EXPECT_NE(r.errorOutput.find("touch " + pwned), std::string::npos) << r.errorOutput;
  EXPECT_FALSE(std::filesystem::exists(pwned));
}

TEST(RunProgram, APathWithAQuoteIsOneArgument) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("O'Brien"));
  const std::string file = dir.file("O'Brien/x y");
  const plugin::ProgramResult r = plugin::runProgram("touch", {file});
  EXPECT_TRUE(r.succeeded()) << r.errorOutput;
  EXPECT_EQ(r.errorOutput, "");
  EXPECT_TRUE(std::filesystem::exists(file));
}

TEST(RunProgram, AMissingProgramIsNotFound) {
  EXPECT_THROW(plugin::runProgram("ompl_dqn_no_such_program", {}), plugin::ProgramNotFound);
}

TEST(RunProgram, LastLineIsOneEscapedBoundedLine) {
  EXPECT_EQ(plugin::lastLine(""), "");
  EXPECT_EQ(plugin::lastLine("\n\n"), "");
  EXPECT_EQ(plugin::lastLine("Traceback\n  File x\nValueError: bad\n"), "ValueError: bad");
  EXPECT_EQ(plugin::lastLine("a\x1b[31mb\0c"), "a\\x1b[31mb");
  EXPECT_EQ(plugin::lastLine(std::string("a\x1b") + '\0' + "c"), "a\\x1b\\x00c");
  EXPECT_EQ(plugin::lastLine(std::string(1000, 'x'), 10), std::string(10, 'x') + "...");
}

TEST(BenchmarkDatabase, AFullDiskAndAFailedRunAreDifferentReasons) {
  plugin::ProgramResult ok;
  EXPECT_EQ(plugin::statisticsFailure(ok), "");
  plugin::ProgramResult full;
  full.exitCode = 1;
  full.errorOutput =
      "Traceback (most recent call last):\n  File \"x\"\nsqlite3.OperationalError: database or disk is "
      "full\n";
  EXPECT_EQ(plugin::statisticsFailure(full),
            "disk full (ompl_benchmark_statistics: sqlite3.OperationalError: database or disk is full)");
  plugin::ProgramResult nospace;
  nospace.exitCode = 1;
  nospace.errorOutput = "OSError: [Errno 28] No space left on device\n";
  EXPECT_EQ(plugin::statisticsFailure(nospace).rfind("disk full (", 0), 0u);
  plugin::ProgramResult bad;
  bad.exitCode = 1;
  bad.errorOutput = "Traceback\nValueError: not a log\n";
  EXPECT_EQ(plugin::statisticsFailure(bad),
            "ompl_benchmark_statistics failed (exit 1): ValueError: not a log");
  plugin::ProgramResult killed;
  killed.exitCode = -1;
  killed.signal = 9;
  EXPECT_EQ(plugin::statisticsFailure(killed), "ompl_benchmark_statistics failed (killed by signal 9)");
}

TEST(BenchmarkDatabase, NotALogIsOneLineNamingTheDatabase) {
  TempDir dir;
  const std::string log = dir.write("-not'a log.log", "hello\n");
  const std::string db = dir.file("O'Brien.db");
  try {
    plugin::writeBenchmarkDatabase(log, db);
    FAIL() << "accepted a file that is not a benchmark log";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(db + ": ompl_benchmark_statistics failed (exit 1): ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_FALSE(std::filesystem::exists(db));
}
