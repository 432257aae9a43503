#pragma once
// Shared by the fuzz targets: the input bytes as a file (our parsers read files), and the rule
// that a tagmesh::Error is the expected answer to bad input while anything else escaping
// (another exception, a crash, a sanitizer report) is a finding.
#include "tagmesh/segmentation/Error.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace tagmesh::fuzz {

/// A per-process scratch folder (in /dev/shm when there is one: the targets write a file per input).
inline const std::filesystem::path& scratch()
{
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    auto d = base / ("tagmesh-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path writeInput(const std::string& name, const std::uint8_t* data, std::size_t size)
{
  const auto p = scratch() / name;
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

template <class F> void refusedOrAccepted(F&& f)
{
  try {
    f();
  } catch (const tagmesh::Error&) {
    // bad input, refused with a message: what should happen
  }
}

} // namespace tagmesh::fuzz
