#pragma once
// Shared by the ITK filter classes of tag analysis: 2D ITK images to and from FloatImage, and
// a tag family given in millimetres to one in pixels. Pulls in ITK headers, so only ITK
// pipeline code includes it; the library itself never does.
#include "tagmesh/segmentation/GaborFilterBank.h"

#include <itkImage.h>
#include <itkImageRegionConstIterator.h>
#include <itkImageRegionIterator.h>

#include <cmath>

namespace tagmesh {

/// Pixels of `image` (buffered region, x fastest) as a FloatImage: column u = index[0].
template <typename TImage>
FloatImage toFloatImage(const TImage* image)
{
  static_assert(TImage::ImageDimension == 2, "tag analysis works on 2D slices");
  const auto region = image->GetBufferedRegion();
  FloatImage out(static_cast<int>(region.GetSize(0)), static_cast<int>(region.GetSize(1)));
  itk::ImageRegionConstIterator<TImage> it(image, region);
  for (float& x : out.data) {
    x = static_cast<float>(it.Get());
    ++it;
  }
  return out;
}

/// Copies `values` into `output`, which takes the region of `values` from its requested region.
template <typename TImage>
void fromFloatImage(const FloatImage& values, TImage* output)
{
  output->SetBufferedRegion(output->GetRequestedRegion());
  output->Allocate();
  itk::ImageRegionIterator<TImage> it(output, output->GetBufferedRegion());
  for (float x : values.data) {
    it.Set(static_cast<typename TImage::PixelType>(x));
    ++it;
  }
}

/// Pixel size of `image` in mm when the pixels are square (within 1 %), else 0.
template <typename TImage>
double squarePixelSize(const TImage* image)
{
  const auto s = image->GetSpacing();
  return std::abs(s[0] - s[1]) <= 0.01 * std::max(s[0], s[1]) ? 0.5 * (s[0] + s[1]) : 0.0;
}

} // namespace tagmesh
