#pragma once
// Shared by the ITK filter classes of tag analysis: 2D ITK images to and from FloatImage,
// the pixel size, and their whole-slice base class. Pulls in ITK headers, so only ITK
// pipeline code includes it; the library itself never does.
#include "tagmesh/segmentation/GaborFilterBank.h"

#include <itkImage.h>
#include <itkImageRegionConstIterator.h>
#include <itkImageRegionIterator.h>
#include <itkImageToImageFilter.h>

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

/// Base of filters that work in the Fourier domain: they need the whole slice in and give
/// the whole slice out, whatever region downstream asks for.
template <typename TInputImage, typename TOutputImage>
class WholeSliceImageFilter : public itk::ImageToImageFilter<TInputImage, TOutputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(WholeSliceImageFilter);
  using Superclass = itk::ImageToImageFilter<TInputImage, TOutputImage>;
  itkTypeMacro(WholeSliceImageFilter, ImageToImageFilter);

protected:
  WholeSliceImageFilter() = default;
  ~WholeSliceImageFilter() override = default;
  void GenerateInputRequestedRegion() override
  {
    Superclass::GenerateInputRequestedRegion();
    if (auto* input = const_cast<TInputImage*>(this->GetInput()))
      input->SetRequestedRegionToLargestPossibleRegion();
  }
  void EnlargeOutputRequestedRegion(itk::DataObject* output) override
  {
    Superclass::EnlargeOutputRequestedRegion(output);
    output->SetRequestedRegionToLargestPossibleRegion();
  }
};

} // namespace tagmesh
