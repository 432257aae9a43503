#include "ItkImageFiles.h"

#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/LibraryMessages.h"

#include <gdcmReader.h>
#include <gdcmTrace.h>
#include <itkGDCMImageIO.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>

#include <algorithm>

namespace tagmesh::detail {
namespace {

template <unsigned D>
typename itk::Image<std::uint16_t, D>::Pointer toItk(const RawImage& raw)
{
  using Image = itk::Image<std::uint16_t, D>;
  auto img = Image::New();
  typename Image::SizeType size;
  typename Image::PointType origin;
  typename Image::SpacingType spacing;
  typename Image::DirectionType dir;
  dir.SetIdentity();
  for (unsigned d = 0; d < D; ++d) {
    size[d] = raw.size[d];
    origin[d] = raw.origin[d];
    spacing[d] = raw.spacing[d];
  }
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c)
      dir[r][c] = raw.direction[3 * r + c];
  img->SetRegions(typename Image::RegionType(size));
  img->Allocate();
  std::copy(raw.pixels.begin(), raw.pixels.end(), img->GetBufferPointer());
  img->SetOrigin(origin);
  img->SetSpacing(spacing);
  img->SetDirection(dir);
  return img;
}

template <unsigned D>
RawImage fromItk(itk::Image<std::uint16_t, D>* img)
{
  RawImage raw;
  const auto size = img->GetLargestPossibleRegion().GetSize();
  std::size_t n = 1;
  for (unsigned d = 0; d < D; ++d) {
    raw.size[d] = size[d];
    raw.origin[d] = img->GetOrigin()[d];
    raw.spacing[d] = img->GetSpacing()[d];
    n *= size[d];
  }
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 3; ++c)
      raw.direction[3 * r + c] = img->GetDirection()[r][c];
  raw.pixels.assign(img->GetBufferPointer(), img->GetBufferPointer() + n);
  return raw;
}

std::string trimDicom(std::string v)
{
  while (!v.empty() && (v.back() == ' ' || v.back() == '\0'))
    v.pop_back();
  return v;
}

} // namespace

void writeDicomImage(const RawImage& image, const DicomTags& tags, const std::string& file)
{
  auto io = itk::GDCMImageIO::New();
  io->KeepOriginalUIDOn();
  auto img = toItk<3>(image);
  // The writer hands the image's dictionary to the IO, so the tags go on the image.
  itk::MetaDataDictionary dict;
  for (const auto& [tag, value] : tags)
    itk::EncapsulateMetaData<std::string>(dict, tag, value);
  img->SetMetaDataDictionary(dict);
  auto writer = itk::ImageFileWriter<itk::Image<std::uint16_t, 3>>::New();
  writer->SetImageIO(io);
  writer->SetInput(img);
  writer->SetFileName(file);
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    throw Error(file + ": cannot write DICOM (" + std::string(e.GetDescription()) + ")");
  }
}

RawImage readDicomImage(const std::string& file, DicomTags& tags)
{
  long long pixelBytes = -1;
  {
    // ITK fills an image without pixel data with zeros (GDCM only warns): refuse it here.
    gdcm::Reader header;
    header.SetFileName(file.c_str());
    if (!header.Read())
      throw Error(file + ": not a readable DICOM file (corrupt or truncated)");
    const gdcm::DataSet& ds = header.GetFile().GetDataSet();
    if (!ds.FindDataElement(gdcm::Tag(0x7fe0, 0x0010)))
      throw Error(file + ": no pixel data (7FE0,0010)");
    pixelBytes = ds.GetDataElement(gdcm::Tag(0x7fe0, 0x0010)).GetByteValue()
                     ? static_cast<long long>(ds.GetDataElement(gdcm::Tag(0x7fe0, 0x0010)).GetByteValue()->GetLength())
                     : -1; // encapsulated (compressed) pixel data: no plain length to check
  }
  auto io = itk::GDCMImageIO::New();
  auto reader = itk::ImageFileReader<itk::Image<std::uint16_t, 3>>::New();
  reader->SetImageIO(io);
  reader->SetFileName(file);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw Error(file + ": not a readable DICOM image (" + std::string(e.GetDescription()) + ")");
  }
  const auto& dict = io->GetMetaDataDictionary();
  tags.clear();
  for (auto it = dict.Begin(); it != dict.End(); ++it) {
    std::string v;
    if (itk::ExposeMetaData<std::string>(dict, it->first, v))
      tags[it->first] = trimDicom(v);
  }
  RawImage raw = fromItk<3>(reader->GetOutput());
  const auto bits = tags.find("0028|0100");
  const long long bytesPerPixel = bits != tags.end() ? std::max(1, std::atoi(bits->second.c_str()) / 8) : 2;
  const long long expected = static_cast<long long>(raw.size[0] * raw.size[1] * raw.size[2]) * bytesPerPixel;
  if (pixelBytes >= 0 && pixelBytes < expected)
    throw Error(file + ": pixel data truncated (" + std::to_string(pixelBytes) + " of " + std::to_string(expected) +
                " bytes)");
  return raw;
}

bool isDicomFile(const std::string& file) { return itk::GDCMImageIO::New()->CanReadFile(file.c_str()); }

void writeVolumeImage(const RawImage& image, const std::string& file, bool meta)
{
  auto writer = itk::ImageFileWriter<itk::Image<std::uint16_t, 4>>::New();
  if (meta)
    writer->SetImageIO(itk::MetaImageIO::New());
  else
    writer->SetImageIO(itk::NiftiImageIO::New());
  writer->SetInput(toItk<4>(image));
  writer->SetFileName(file);
  writer->SetUseCompression(true);
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    throw Error(file + ": cannot write image (" + std::string(e.GetDescription()) + ")");
  }
}

RawImage readVolumeImage(const std::string& file, bool meta)
{
  auto reader = itk::ImageFileReader<itk::Image<std::uint16_t, 4>>::New();
  if (meta)
    reader->SetImageIO(itk::MetaImageIO::New());
  else
    reader->SetImageIO(itk::NiftiImageIO::New());
  reader->SetFileName(file);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw Error(file + ": not a readable " + (meta ? "MetaImage" : "NIfTI") + " image (" +
                std::string(e.GetDescription()) + ")");
  }
  return fromItk<4>(reader->GetOutput());
}

} // namespace tagmesh::detail

namespace tagmesh {

void setLibraryMessages(bool show)
{
  itk::Object::SetGlobalWarningDisplay(show);
  gdcm::Trace::SetWarning(show);
  gdcm::Trace::SetError(show);
  gdcm::Trace::SetDebug(false);
}

} // namespace tagmesh
