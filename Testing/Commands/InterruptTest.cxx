// A run killed with SIGINT or SIGTERM at any point leaves no partial file: the output folder is
// as it was (absent, or holding only what it held before), or, when the signal came after the
// run had finished, complete.
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

// Starts `tagmesh fit --contours ... -o out` (output discarded); returns its pid.
pid_t startFit(const fs::path& out)
{
  const std::string contours = (test::exampleData() / "study/truth/contours.csv").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(TAGMESH_EXE, TAGMESH_EXE, "fit", "--contours", contours.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

std::vector<std::string> entries(const fs::path& dir)
{
  std::vector<std::string> e;
  std::error_code ec;
  if (fs::exists(dir, ec))
    for (const auto& x : fs::recursive_directory_iterator(dir))
      e.push_back(fs::relative(x.path(), dir).string());
  std::sort(e.begin(), e.end());
  return e;
}

} // namespace

TEST(Interrupt, KilledFitLeavesNoPartialFiles)
{
  const fs::path dir = test::tempDir("interrupt");
  fs::create_directories(dir);
  // The uninterrupted run: its duration sets the kill times, its files the complete set.
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t full = startFit(dir / "full");
  int status = 0;
  ::waitpid(full, &status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const auto complete = entries(dir / "full");
  ASSERT_GT(complete.size(), 10u);

  int interrupted = 0, k = 0;
  for (double fraction : {0.05, 0.25, 0.45, 0.6, 0.75, 0.85, 0.92, 0.97}) {
    const int sig = k % 2 ? SIGTERM : SIGINT;
    const bool existing = k % 3 == 0; // sometimes into a folder that already holds a file
    const fs::path out = dir / ("run" + std::to_string(k++));
    if (existing) {
      fs::create_directories(out);
      std::ofstream(out / "notes.txt") << "mine\n";
    }
    const auto before = entries(out);
    const pid_t pid = startFit(out);
    std::this_thread::sleep_for(std::chrono::duration<double>(fraction * seconds));
    ::kill(pid, sig);
    ::waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) {
      ++interrupted;
      EXPECT_EQ(WTERMSIG(status), sig);
      EXPECT_EQ(entries(out), before) << "killed at " << fraction << " of the run";
    } else { // finished before the signal: then complete
      ASSERT_TRUE(WIFEXITED(status)) << fraction;
      EXPECT_EQ(WEXITSTATUS(status), 0);
      auto got = entries(out);
      got.erase(std::remove(got.begin(), got.end(), "notes.txt"), got.end());
      EXPECT_EQ(got, complete) << "finished at " << fraction;
    }
  }
  EXPECT_GE(interrupted, 5) << "the signals came too late to test anything";

  // Mid-write: the signal as soon as the staging folder appears, while files are written.
  for (int sig : {SIGINT, SIGTERM}) {
    const fs::path out = dir / ("midwrite" + std::to_string(sig));
    const pid_t pid = startFit(out);
    bool staging = false;
    for (int i = 0; i < 20000 && !staging; ++i) {
      std::error_code ec;
      if (fs::exists(out, ec))
        for (const auto& e : fs::directory_iterator(out, ec))
          staging = staging || e.path().filename().string().rfind(".tagmesh-stage-", 0) == 0;
      if (!staging)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_TRUE(staging) << "never saw the staging folder";
    ::kill(pid, sig);
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_FALSE(fs::exists(out)) << "left: " << ::testing::PrintToString(entries(out));
  }
}
