// A run killed with SIGINT or SIGTERM at any point leaves no partial file: the output folder is
// as it was (absent, or holding only what it held before), or, when the signal came after the
// run had finished, complete. The kill points are stages of the run, seen in its staging folder.
#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <iostream>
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

/// The staging folder of a run into `out`, or empty while there is none.
fs::path stagingFolder(const fs::path& out)
{
  std::error_code ec;
  if (fs::exists(out, ec))
    for (const auto& e : fs::directory_iterator(out, ec))
      if (e.path().filename().string().rfind(".tagmesh-stage-", 0) == 0)
        return e.path();
  return {};
}

/// Waits until the run `pid` has staged `file` (empty: until the staging folder appears), or
/// has ended; true when the file was seen with the run still going.
bool waitForStaged(pid_t pid, const fs::path& out, const std::string& file)
{
  for (;;) {
    const fs::path stage = stagingFolder(out);
    std::error_code ec;
    if (!stage.empty() && (file.empty() || fs::exists(stage / file, ec)))
      return true;
    if (::waitpid(pid, nullptr, WNOHANG) == pid)
      return false; // ended (and reaped) before
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

} // namespace

TEST(Interrupt, KilledFitLeavesNoPartialFiles)
{
  const fs::path dir = test::tempDir("interrupt");
  fs::create_directories(dir);
  // The uninterrupted run: its files are the complete set.
  const pid_t full = startFit(dir / "full");
  int status = 0;
  ::waitpid(full, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const auto complete = entries(dir / "full");
  ASSERT_GT(complete.size(), 10u);

  // Killed at points of the run that the staging folder shows (so that the load of the
  // machine does not move them): as it appears, then after each stage's first file.
  int interrupted = 0, k = 0;
  for (const char* file : {"", "model_remeshed.vtp", "landmarks.csv", "pass1.vtp", "fitted.vtp", "tps.vtp",
                           "myocardium.vtu", "summary.json"}) {
    const int sig = k % 2 ? SIGTERM : SIGINT;
    const bool existing = k % 3 == 0; // sometimes into a folder that already holds a file
    const fs::path out = dir / ("run" + std::to_string(k++));
    if (existing) {
      fs::create_directories(out);
      std::ofstream(out / "notes.txt") << "mine\n";
    }
    const auto before = entries(out);
    const pid_t pid = startFit(out);
    const bool running = waitForStaged(pid, out, file);
    if (running) {
      ::kill(pid, sig);
      ::waitpid(pid, &status, 0);
    }
    if (running && WIFSIGNALED(status)) {
      ++interrupted;
      EXPECT_EQ(WTERMSIG(status), sig);
      EXPECT_EQ(entries(out), before) << "killed after " << file << " was staged";
    } else { // finished before the signal: then complete
      if (running) {
        ASSERT_TRUE(WIFEXITED(status)) << file;
        EXPECT_EQ(WEXITSTATUS(status), 0);
      }
      auto got = entries(out);
      got.erase(std::remove(got.begin(), got.end(), "notes.txt"), got.end());
      EXPECT_EQ(got, complete) << "finished before " << file << " was seen";
    }
  }
  std::cout << interrupted << " of " << k << " runs killed while running\n";
  EXPECT_GE(interrupted, 6) << "most runs must have been killed while running";

  // Mid-write: the signal as soon as the staging folder appears, while files are written.
  for (int sig : {SIGINT, SIGTERM}) {
    const fs::path out = dir / ("midwrite" + std::to_string(sig));
    const pid_t pid = startFit(out);
    EXPECT_TRUE(waitForStaged(pid, out, "")) << "never saw the staging folder";
    ::kill(pid, sig);
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_FALSE(fs::exists(out)) << "left: " << ::testing::PrintToString(entries(out));
  }
}
