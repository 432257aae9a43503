#pragma once
// The de-tagged image: the tag pattern removed by notches in the Fourier domain at each
// family's wave vector, its second harmonic, and the sums and differences of two families,
// each notch wide enough for the spacing and angle changes of a heart cycle. What remains is
// the anatomy (blurred across the tags only), on which the boundaries are found.
#include "tagmesh/segmentation/GaborFilterBank.h"

namespace tagmesh {

/// `width`: notch sigma as a fraction of the family's frequency. With no families the image
/// is returned unchanged (untagged cine).
FloatImage suppressTags(const FloatImage& image, const std::vector<TagFamily>& families, double width = 0.3);

} // namespace tagmesh
