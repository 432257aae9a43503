#include "tagmesh/segmentation/OutputStage.h"

#include "tagmesh/segmentation/Error.h"

#include "InterruptCleanup.h"

#include <fstream>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tagmesh {

void installInterruptCleanup() { detail::installInterruptHandlers(); }

void refuseOutputOverInputs(const fs::path& output, const std::vector<fs::path>& inputs)
{
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(fs::absolute(output, ec), ec);
  for (const fs::path& in : inputs) {
    if (in.empty())
      continue;
    std::error_code e2;
    if (fs::weakly_canonical(fs::absolute(in, e2), e2) == out)
      throw Error("-o: " + output.string() + " is the input " + in.string() +
                  "; TagMesh never writes over its inputs, choose another output");
  }
}

OutputStage::OutputStage(const fs::path& outputDir) : outputDir_(outputDir)
{
  std::error_code ec;
  if (fs::exists(outputDir_, ec)) {
    if (!fs::is_directory(outputDir_, ec))
      throw Error("output folder " + outputDir_.string() + " exists and is not a folder");
  } else {
    if (!fs::create_directories(outputDir_, ec) || ec)
      throw Error("cannot create output folder " + outputDir_.string() + ": " + ec.message());
    createdOutputDir_ = true;
    createdSlot_ = detail::rememberPending(fs::absolute(outputDir_, ec).c_str(), detail::PendingKind::EmptyFolder);
  }
  stageDir_ = outputDir_ / (".tagmesh-stage-" + std::to_string(::getpid()));
  stageSlot_ = detail::rememberPending(fs::absolute(stageDir_, ec).c_str(), detail::PendingKind::Tree);
  fs::remove_all(stageDir_, ec);
  if (!fs::create_directory(stageDir_, ec) || ec) {
    if (createdOutputDir_)
      fs::remove(outputDir_, ec);
    throw Error("cannot write into output folder " + outputDir_.string() + " (permission denied?)");
  }
}

OutputStage::~OutputStage()
{
  std::error_code ec;
  fs::remove_all(stageDir_, ec);
  if (!committed_ && createdOutputDir_)
    fs::remove(outputDir_, ec); // only succeeds when still empty
  detail::forgetPending(stageSlot_);
  detail::forgetPending(createdSlot_);
}

fs::path OutputStage::path(const fs::path& relative)
{
  const fs::path p = stageDir_ / relative;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec)
    throw Error("cannot create folder " + p.parent_path().string() + ": " + ec.message());
  return p;
}

void OutputStage::commit()
{
  for (const auto& entry : fs::directory_iterator(stageDir_)) {
    const fs::path target = outputDir_ / entry.path().filename();
    std::error_code ec;
    fs::remove_all(target, ec);
    fs::rename(entry.path(), target, ec);
    if (ec)
      throw Error("cannot move " + entry.path().string() + " to " + target.string() + ": " + ec.message());
  }
  committed_ = true;
  detail::forgetPending(createdSlot_); // the folder now holds the results
  createdSlot_ = -1;
}

void writeThroughTemporary(const fs::path& path, const std::function<bool(const fs::path&)>& write)
{
  const fs::path tmp = path.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" + path.filename().string());
  std::error_code ec;
  bool ok = false;
  const int slot = detail::rememberPending(fs::absolute(tmp, ec).c_str(), detail::PendingKind::File);
  struct Forget {
    int s;
    ~Forget() { detail::forgetPending(s); }
  } forget{slot};
  try {
    ok = write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  if (ok)
    fs::rename(tmp, path, ec);
  if (!ok || ec) {
    fs::remove(tmp, ec);
    throw Error("cannot write " + path.string() + (ec ? ": " + ec.message() : std::string()));
  }
}

void writeFileAtomically(const fs::path& path, const std::string& text)
{
  writeThroughTemporary(path, [&text](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    return out && (out << text) && out.flush();
  });
}

} // namespace tagmesh
