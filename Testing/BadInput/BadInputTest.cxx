// Runs every bad-input case (BadInputCases.cxx) through the tagmesh command: exit code 2, one
// line on stderr that names the file or field at fault, the output folder exactly as before,
// and the inputs untouched.
#include "BadInputCases.h"

#include "tagmesh/test/TestSupport.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace tagmesh;
using badinput::Case;

namespace {

/// Every entry below `dir` with its contents (files) or "<dir>".
std::map<std::string, std::string> snapshot(const fs::path& dir)
{
  std::map<std::string, std::string> s;
  std::error_code ec;
  if (!fs::exists(dir, ec))
    return s;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string rel = fs::relative(it->path(), dir).string();
    if (it->is_directory(ec)) {
      s[rel] = "<dir>";
      continue;
    }
    std::ifstream in(it->path(), std::ios::binary);
    std::stringstream b;
    b << in.rdbuf();
    s[rel] = in ? b.str() : "<unreadable>";
  }
  return s;
}

std::string substitute(std::string s, const std::map<std::string, std::string>& with)
{
  for (const auto& [key, value] : with)
    for (std::size_t i; (i = s.find(key)) != std::string::npos;)
      s.replace(i, key.size(), value);
  return s;
}

class Refused : public ::testing::TestWithParam<Case> {};

} // namespace

TEST_P(Refused, ExitTwoOneLineNamingTheFaultNoOutput)
{
  const Case& c = GetParam();
  if (c.needsNonRoot && ::geteuid() == 0)
    GTEST_SKIP() << "running as root, which reads any file";
  const fs::path fx = badinput::fixture();
  const fs::path dir = test::tempDir("badinput-" + c.name);
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "before\n";
  if (c.setup)
    c.setup(dir, fx);
  const auto before = snapshot(dir);
  const std::string args = substitute(c.args, {{"{fx}", fx.string()}, {"{case}", dir.string()}, {"{out}", out.string()}});
  const auto r = test::runTagmesh(args);
  EXPECT_EQ(r.exitCode, 2) << "tagmesh " << args << "\nstderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line:\n" << r.err;
  EXPECT_EQ(r.err.rfind("tagmesh: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(c.fragment), std::string::npos) << "'" << c.fragment << "' not named in: " << r.err;
  EXPECT_TRUE(snapshot(dir) == before) << "the case folder (inputs and output) changed";
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec))
    fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec); // so that the next run can remove it
}

INSTANTIATE_TEST_SUITE_P(Case, Refused, ::testing::ValuesIn(badinput::cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

TEST(BadInput, CountOfCases)
{
  std::cout << "bad-input cases: " << badinput::cases().size() << "\n";
  EXPECT_GE(badinput::cases().size(), 100u);
}
