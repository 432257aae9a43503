#include "SweepVariant.h"

#include "tagmesh/phantom/Random.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tagmesh::sweep {
namespace {

std::string num(double v)
{
  std::ostringstream s;
  s << std::round(v * 1000) / 1000;
  return s.str();
}

} // namespace

bool Variant::realistic() const
{
  return misregistrationMm > 0 || coilBias > 0 || epicardialFatMm > 0 || baseDescentMm > 0 || washoutFrames > 0 ||
         papillary || smallHeart || cine;
}

std::string Variant::group() const
{
  if (cine) { // with a realism effect besides the contrast, or (the sweep's --cine) without
    Variant contrastOnly = *this;
    contrastOnly.cine = false;
    return contrastOnly.realistic() ? "cine" : "cine-plain";
  }
  if (realistic())
    return tagged ? "realism" : "realism-untagged";
  if (!tagged)
    return "untagged";
  return snr < 12 ? "default-snr<12" : "default";
}

std::vector<std::string> Variant::phantomArguments() const
{
  std::vector<std::string> a = {"--seed", std::to_string(seed), "--snr", num(snr), "--sa-slices",
                                std::to_string(saSlices), "--la-slices", std::to_string(laSlices), "--frames",
                                std::to_string(frames), "--pixel-size", num(pixelSize), "--matrix",
                                std::to_string(columns), std::to_string(rows)};
  if (cine) {
    a.insert(a.end(), {"--contrast", "cine"});
  } else if (tagged) {
    a.insert(a.end(), {"--tag-spacing", num(tagSpacing), "--tag-angle", num(tagAngle)});
  } else {
    a.push_back("--no-tags");
  }
  auto opt = [&](const char* flag, double v) {
    if (v > 0)
      a.insert(a.end(), {flag, num(v)});
  };
  opt("--misregistration", misregistrationMm);
  opt("--coil-bias", coilBias);
  opt("--epicardial-fat", epicardialFatMm);
  opt("--base-descent", baseDescentMm);
  opt("--blood-washout-frames", washoutFrames);
  if (papillary)
    a.push_back("--papillary");
  if (smallHeart)
    a.push_back("--small-heart");
  return a;
}

std::string Variant::describe() const
{
  std::string s;
  for (const std::string& w : phantomArguments())
    s += (s.empty() ? "" : " ") + w;
  return s;
}

Variant drawVariant(std::uint64_t sweepSeed, int k, double realismShare)
{
  phantom::Random r(phantom::hashSeed(sweepSeed, 0x5eeb, static_cast<std::uint64_t>(k)));
  Variant v;
  v.index = k;
  v.seed = 1000 + r.next() % 100000;
  v.snr = std::exp(r.uniform(std::log(6.0), std::log(30.0))); // as many low-SNR as high-SNR studies
  v.tagSpacing = r.uniform(5, 9);
  v.tagAngle = r.uniform(0, 45);
  v.saSlices = 1 + static_cast<int>(r.next() % 9);
  v.laSlices = static_cast<int>(r.next() % 4);
  v.frames = 12 + static_cast<int>(r.next() % 19);
  v.pixelSize = r.uniform(1.2, 2.2);
  v.columns = 160 + static_cast<int>(r.next() % 97);
  v.rows = r.uniform() < 0.5 ? v.columns : 160 + static_cast<int>(r.next() % 97);
  v.tagged = r.uniform() >= 0.2;
  if (r.uniform() < realismShare) {
    // Each effect on or off at random, at least one on.
    const bool high = r.uniform() < 0.3; // all of them, as `--realism high` would
    v.misregistrationMm = high || r.uniform() < 0.5 ? r.uniform(1, 5) : 0;
    v.coilBias = high || r.uniform() < 0.5 ? r.uniform(0.1, 0.4) : 0;
    v.epicardialFatMm = high || r.uniform() < 0.5 ? r.uniform(2, 6) : 0;
    v.baseDescentMm = high || r.uniform() < 0.5 ? r.uniform(8, 12) : 0;
    v.washoutFrames = high || r.uniform() < 0.5 ? 1 + static_cast<int>(r.next() % 3) : 0;
    v.papillary = high || r.uniform() < 0.5;
    v.smallHeart = high || r.uniform() < 0.3;
    v.cine = !v.tagged && r.uniform() < 0.5;
    if (!v.realistic())
      v.papillary = true;
  }
  return v;
}

Variant quickVariant(Variant v)
{
  v.saSlices = std::min(v.saSlices, 3);
  v.laSlices = std::min(v.laSlices, 1);
  v.frames = 12;
  v.columns = v.rows = 160;
  return v;
}

Variant cineVariant(Variant v)
{
  v.tagged = false;
  v.cine = true;
  return v;
}

} // namespace tagmesh::sweep
