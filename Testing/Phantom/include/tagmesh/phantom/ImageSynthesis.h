#pragma once
// Image formation of one slice frame: each pixel averages the signal over its in-plane area
// (2 x 2 samples) and the slice profile (4 heights through the thickness, 12 where a boundary
// crosses the slab: partial volume and through-plane averaging), then gets Rician noise
// (magnitude of complex Gaussian noise) and is stored as a 12-bit value (signal 1.0 = 1000).
#include "tagmesh/phantom/Anatomy.h"
#include "tagmesh/phantom/ImagingPlan.h"

#include <cstdint>
#include <vector>

namespace tagmesh::phantom {

constexpr double kIntensityScale = 1000.0;

/// Noise-free signal image (row-major, rows x columns) of `slice` at time t; `refinedSlab`
/// false: 4 heights everywhere (PhantomOptions::refinedSlab).
std::vector<double> renderSignal(const Anatomy& anatomy, const ImagingPlan& plan, const PlannedSlice& slice, double t,
                                 bool refinedSlab);

/// Adds Rician noise with sigma = myocardial signal / snr (0.35 tagged, 0.25 cine) and quantises.
std::vector<std::uint16_t> addNoiseAndQuantize(const std::vector<double>& signal, double snr, std::uint64_t seed,
                                               Contrast contrast = Contrast::Tagged);

} // namespace tagmesh::phantom
