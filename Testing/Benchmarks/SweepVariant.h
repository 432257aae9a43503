#pragma once
// One phantom study of the robustness sweep: options drawn from the ranges real scans span
// (SNR 6-30, tags 5-9 mm at 0-45 degrees, 1-9 SA and 0-3 LA slices, 12-30 frames, pixels of
// 1.2-2.2 mm, matrices of 160-256 either way), a fifth untagged, and in some variants the
// phantom's realism options, each on or off.
#include <cstdint>
#include <string>
#include <vector>

namespace tagmesh::sweep {

struct Variant {
  int index = 0;
  std::uint64_t seed = 1;
  double snr = 20, tagSpacing = 7, tagAngle = 45, pixelSize = 1.4;
  int saSlices = 7, laSlices = 2, frames = 20, columns = 144, rows = 144;
  bool tagged = true;
  // Realism (0 / false = off).
  double misregistrationMm = 0, coilBias = 0, epicardialFatMm = 0, baseDescentMm = 0;
  int washoutFrames = 0;
  bool papillary = false, smallHeart = false, cine = false;

  bool realistic() const;
  /// The option group the sweep's table reports it under ("default", "untagged", "realism", ...).
  std::string group() const;
  /// Arguments of `tagmesh phantom` after `-o DIR`.
  std::vector<std::string> phantomArguments() const;
  /// One line: every option that differs from the defaults.
  std::string describe() const;
};

/// Variant k of the sweep seeded by `sweepSeed` (the same pair always gives the same variant).
/// `realismShare`: the fraction of variants with realism options.
Variant drawVariant(std::uint64_t sweepSeed, int k, double realismShare = 0.4);

/// Shrinks a variant to test size (at most 3 SA, 1 LA slices, 12 frames, 160 x 160 pixels), keeping
/// its other draws: the ctest subset runs these.
Variant quickVariant(Variant v);

/// The same variant as an untagged cine (bSSFP) study, its other draws kept: the sweep's
/// `--cine` measures the contrast most clinical studies have.
Variant cineVariant(Variant v);

} // namespace tagmesh::sweep
