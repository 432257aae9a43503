#pragma once
// ITK pipeline wrapper of suppressTags(): a tagged 2D slice in, the de-tagged image out (same
// geometry). Tag families are given in millimetres and degrees (from the image's x axis
// towards its y axis); with none the image passes through unchanged (untagged cine). Thin:
// parameters, input checks, a call to the free function. Include it only in ITK code.
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/ItkTagImageConversion.h"
#include "tagmesh/segmentation/TagSuppression.h"

namespace tagmesh {

template <typename TInputImage, typename TOutputImage = itk::Image<float, 2>>
class TagSuppressionImageFilter : public WholeSliceImageFilter<TInputImage, TOutputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(TagSuppressionImageFilter);
  using Self = TagSuppressionImageFilter;
  using Superclass = WholeSliceImageFilter<TInputImage, TOutputImage>;
  using Pointer = itk::SmartPointer<Self>;
  using ConstPointer = itk::SmartPointer<const Self>;
  itkNewMacro(Self);
  itkTypeMacro(TagSuppressionImageFilter, WholeSliceImageFilter);

  /// Adds a family of tag lines: spacing in mm, line direction in degrees.
  void AddTagFamily(double spacingMm, double angleDeg)
  {
    m_Families.push_back({spacingMm, angleDeg});
    this->Modified();
  }
  void ClearTagFamilies()
  {
    m_Families.clear();
    this->Modified();
  }
  /// Notch sigma as a fraction of each family's frequency.
  itkSetMacro(NotchWidth, double);
  itkGetConstMacro(NotchWidth, double);

protected:
  TagSuppressionImageFilter() = default;
  ~TagSuppressionImageFilter() override = default;

  void GenerateData() override
  {
    const TInputImage* input = this->GetInput();
    const double pixel = squarePixelSize(input);
    if (pixel <= 0)
      itkExceptionMacro("pixels are not square (spacing " << input->GetSpacing() << "); resample the slice first");
    if (!(m_NotchWidth > 0))
      itkExceptionMacro("NotchWidth must be positive, got " << m_NotchWidth);
    std::vector<TagFamily> families;
    for (const TagFamily& f : m_Families) {
      if (!(f.spacing > 0))
        itkExceptionMacro("tag spacing must be positive, got " << f.spacing << " mm");
      families.push_back({f.spacing / pixel, f.angle});
    }
    FloatImage out;
    try {
      out = suppressTags(toFloatImage(input), families, m_NotchWidth);
    } catch (const Error& e) {
      itkExceptionMacro(<< e.what());
    }
    fromFloatImage(out, this->GetOutput());
  }

  void PrintSelf(std::ostream& os, itk::Indent indent) const override
  {
    Superclass::PrintSelf(os, indent);
    for (const TagFamily& f : m_Families)
      os << indent << "TagFamily: spacing " << f.spacing << " mm, angle " << f.angle << " deg\n";
    os << indent << "NotchWidth: " << m_NotchWidth << "\n";
  }

private:
  std::vector<TagFamily> m_Families; ///< in mm and degrees
  double m_NotchWidth = 0.3;
};

} // namespace tagmesh
