// A phantom study with the options of a sweep variant that a test keeps (seed, noise, slices,
// frames, pixel and matrix, tags), written to a fresh temporary folder.
#pragma once

#include "tagmesh/phantom/PhantomStudy.h"
#include "tagmesh/test/TestSupport.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace tagmesh::test {

struct SweepVariant {
  std::uint64_t seed;
  double snr;
  int sa, la, frames;
  double pixel;
  int columns, rows;
  double spacing, angle;
};

inline std::filesystem::path writeSweepStudy(const SweepVariant& v, const std::string& name)
{
  phantom::PhantomOptions p;
  p.seed = v.seed;
  p.snr = v.snr;
  p.saSlices = v.sa;
  p.laSlices = v.la;
  p.frames = v.frames;
  p.pixelSize = v.pixel;
  p.matrix = v.columns;
  p.matrixRows = v.rows;
  p.tagSpacing = v.spacing;
  p.tagAngle = v.angle;
  const std::filesystem::path dir = tempDir(name + "-" + std::to_string(v.seed));
  phantom::writePhantomStudy(p, dir);
  return dir;
}

} // namespace tagmesh::test
