#pragma once
// ITK pipeline wrapper of gaborTagResponses() for one tag family: a 2D scalar image in, the
// response magnitude, local phase and tag centre-line map out (outputs 0, 1, 2), with the
// input's geometry. Thin: parameters, input checks, a call to the free function. The tag
// spacing is in millimetres (the image spacing converts it), the angle in degrees from the
// image's x axis towards its y axis. Pulls in ITK headers; include it only in ITK code.
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/ItkTagImageConversion.h"

namespace tagmesh {

template <typename TInputImage, typename TOutputImage = itk::Image<float, 2>>
class GaborTagImageFilter : public WholeSliceImageFilter<TInputImage, TOutputImage>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(GaborTagImageFilter);
  using Self = GaborTagImageFilter;
  using Superclass = WholeSliceImageFilter<TInputImage, TOutputImage>;
  using Pointer = itk::SmartPointer<Self>;
  using ConstPointer = itk::SmartPointer<const Self>;
  itkNewMacro(Self);
  itkTypeMacro(GaborTagImageFilter, WholeSliceImageFilter);

  /// Distance between tag lines, mm.
  itkSetMacro(TagSpacing, double);
  itkGetConstMacro(TagSpacing, double);
  /// Direction of the tag lines, degrees from +x towards +y.
  itkSetMacro(TagAngle, double);
  itkGetConstMacro(TagAngle, double);
  /// The sweep of the bank: spacing over nominal * (1 +/- range) and angle over nominal +/- range.
  itkSetMacro(SpacingRange, double);
  itkGetConstMacro(SpacingRange, double);
  itkSetMacro(SpacingSteps, int);
  itkGetConstMacro(SpacingSteps, int);
  itkSetMacro(AngleRange, double);
  itkGetConstMacro(AngleRange, double);
  itkSetMacro(AngleSteps, int);
  itkGetConstMacro(AngleSteps, int);
  /// Spatial Gaussian sigma as a fraction of the tag spacing.
  itkSetMacro(SigmaFactor, double);
  itkGetConstMacro(SigmaFactor, double);

  TOutputImage* GetMagnitudeOutput() { return this->GetOutput(0); }
  TOutputImage* GetPhaseOutput() { return this->GetOutput(1); }
  TOutputImage* GetCentreLineOutput() { return this->GetOutput(2); }

protected:
  GaborTagImageFilter()
  {
    this->SetNumberOfRequiredOutputs(3);
    for (unsigned i = 1; i < 3; ++i)
      this->SetNthOutput(i, this->MakeOutput(i));
  }
  ~GaborTagImageFilter() override = default;

  void GenerateData() override
  {
    const TInputImage* input = this->GetInput();
    const double pixel = squarePixelSize(input);
    if (pixel <= 0)
      itkExceptionMacro("pixels are not square (spacing " << input->GetSpacing() << "); resample the slice first");
    if (!(m_TagSpacing > 0))
      itkExceptionMacro("TagSpacing must be positive, got " << m_TagSpacing << " mm");
    GaborBankOptions options;
    options.spacingRange = m_SpacingRange;
    options.spacingSteps = m_SpacingSteps;
    options.angleRange = m_AngleRange;
    options.angleSteps = m_AngleSteps;
    options.sigmaFactor = m_SigmaFactor;
    std::vector<TagFamilyResponse> r;
    try {
      r = gaborTagResponses(toFloatImage(input), {{m_TagSpacing / pixel, m_TagAngle}}, options);
    } catch (const Error& e) {
      itkExceptionMacro(<< e.what());
    }
    fromFloatImage(r[0].magnitude, this->GetOutput(0));
    fromFloatImage(r[0].phase, this->GetOutput(1));
    fromFloatImage(r[0].centreLines, this->GetOutput(2));
  }

  void PrintSelf(std::ostream& os, itk::Indent indent) const override
  {
    Superclass::PrintSelf(os, indent);
    os << indent << "TagSpacing: " << m_TagSpacing << " mm\n"
       << indent << "TagAngle: " << m_TagAngle << " deg\n"
       << indent << "SpacingRange: " << m_SpacingRange << "\n"
       << indent << "SpacingSteps: " << m_SpacingSteps << "\n"
       << indent << "AngleRange: " << m_AngleRange << " deg\n"
       << indent << "AngleSteps: " << m_AngleSteps << "\n"
       << indent << "SigmaFactor: " << m_SigmaFactor << "\n";
  }

private:
  double m_TagSpacing = 0;
  double m_TagAngle = 0;
  double m_SpacingRange = GaborBankOptions{}.spacingRange;
  int m_SpacingSteps = GaborBankOptions{}.spacingSteps;
  double m_AngleRange = GaborBankOptions{}.angleRange;
  int m_AngleSteps = GaborBankOptions{}.angleSteps;
  double m_SigmaFactor = GaborBankOptions{}.sigmaFactor;
};

} // namespace tagmesh
