#include "ItkImageFiles.h"

#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/LibraryMessages.h"

#include <gdcmReader.h>
#include <gdcmStringFilter.h>
#include <zlib.h>
#include <gdcmTrace.h>
#include <itkGDCMImageIO.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>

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

bool showLibraryMessages = true; // as ITK itself; the tagmesh command hides them unless --verbose

// VNL (inside ITK) writes its numerical complaints straight to std::cerr; while ITK reads or
// writes, those go to a buffer that is dropped unless library messages are shown.
class QuietCerr {
public:
  QuietCerr() : saved_(showLibraryMessages ? nullptr : std::cerr.rdbuf(sink_.rdbuf())) {}
  ~QuietCerr()
  {
    if (saved_)
      std::cerr.rdbuf(saved_);
  }
  QuietCerr(const QuietCerr&) = delete;
  QuietCerr& operator=(const QuietCerr&) = delete;

private:
  std::ostringstream sink_;
  std::streambuf* saved_;
};

// A slice needs its position, orientation and two positive finite pixel spacings.
void checkDicomGeometryTags(const std::string& file, const std::string& position, const std::string& orientation,
                            const std::string& spacing)
{
  if (position.empty() || orientation.empty())
    throw Error(file + ": missing ImagePositionPatient or ImageOrientationPatient");
  if (spacing.empty())
    throw Error(file + ": missing PixelSpacing");
  char* end = nullptr;
  const double a = std::strtod(spacing.c_str(), &end);
  const double b = *end == '\\' ? std::strtod(end + 1, nullptr) : std::nan("");
  if (!(std::isfinite(a) && std::isfinite(b) && a > 0 && b > 0))
    throw Error(file + ": PixelSpacing (0028,0030) '" + spacing + "' is not two positive numbers");
}

// NIfTI-1 (optionally gzipped) holds its 348-byte header and all its voxels. ITK's NIfTI
// library prints its own complaints and reads what a cut-off .nii.gz holds without an error.
void checkNiftiComplete(const std::string& file)
{
  gzFile gz = gzopen(file.c_str(), "rb");
  if (!gz)
    throw Error(file + ": cannot open the NIfTI file");
  unsigned char h[348];
  const int got = gzread(gz, h, sizeof h);
  if (got != static_cast<int>(sizeof h)) {
    gzclose(gz);
    throw Error(file + ": not a NIfTI-1 file (shorter than its 348-byte header)");
  }
  auto i32 = [&](int at, bool swap) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k)
      v |= static_cast<std::uint32_t>(h[at + (swap ? 3 - k : k)]) << (8 * k);
    return static_cast<std::int32_t>(v);
  };
  const bool swap = i32(0, false) != 348;
  if (i32(0, swap) != 348 || !(h[344] == 'n' && (h[345] == '+' || h[345] == 'i') && h[346] == '1')) {
    gzclose(gz);
    throw Error(file + ": not a NIfTI-1 file (bad header size or magic)");
  }
  auto i16 = [&](int at) {
    const std::uint16_t v = swap ? static_cast<std::uint16_t>(h[at] << 8 | h[at + 1])
                                 : static_cast<std::uint16_t>(h[at + 1] << 8 | h[at]);
    return static_cast<std::int16_t>(v);
  };
  const int rank = i16(40), bitpix = i16(72);
  if (rank < 1 || rank > 7 || bitpix <= 0 || bitpix % 8) {
    gzclose(gz);
    throw Error(file + ": NIfTI header with " + std::to_string(rank) + " dimensions and " + std::to_string(bitpix) +
                " bits per voxel is not an image TagMesh reads");
  }
  long long voxels = 1;
  for (int d = 1; d <= rank; ++d) {
    const int n = i16(40 + 2 * d);
    if (n < 1) {
      gzclose(gz);
      throw Error(file + ": NIfTI dimension " + std::to_string(d) + " is " + std::to_string(n));
    }
    voxels *= n;
  }
  float offset = 0;
  std::uint32_t raw = static_cast<std::uint32_t>(i32(108, swap));
  std::memcpy(&offset, &raw, sizeof offset);
  const long long need = static_cast<long long>(std::max(352.f, offset)) + voxels * (bitpix / 8) - 348;
  long long have = 0;
  std::vector<char> buf(1 << 16);
  for (int n; have < need && (n = gzread(gz, buf.data(), static_cast<unsigned>(buf.size()))) > 0;)
    have += n;
  int err = 0;
  gzerror(gz, &err);
  gzclose(gz);
  if (have < need || err < 0)
    throw Error(file + ": truncated NIfTI file (" + std::to_string(have + 348) + " of " + std::to_string(need + 348) +
                " bytes)");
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
    QuietCerr quiet;
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    throw Error(file + ": cannot write DICOM (" + std::string(e.GetDescription()) + ")");
  }
}

RawImage readDicomImage(const std::string& file, DicomTags& tags)
{
  long long pixelBytes = -1, fileBytes = 0;
  {
    // ITK fills an image without pixel data with zeros (GDCM only warns): refuse it here.
    gdcm::Reader header;
    header.SetFileName(file.c_str());
    fileBytes = static_cast<long long>(std::filesystem::file_size(file));
    if (!header.Read())
      throw Error(file + ": not a readable DICOM file (corrupt or truncated)");
    const gdcm::DataSet& ds = header.GetFile().GetDataSet();
    if (!ds.FindDataElement(gdcm::Tag(0x7fe0, 0x0010)))
      throw Error(file + ": no pixel data (7FE0,0010)");
    pixelBytes = ds.GetDataElement(gdcm::Tag(0x7fe0, 0x0010)).GetByteValue()
                     ? static_cast<long long>(ds.GetDataElement(gdcm::Tag(0x7fe0, 0x0010)).GetByteValue()->GetLength())
                     : -1; // encapsulated (compressed) pixel data: no plain length to check
    // Check the geometry tags before ITK sees them: GDCM replaces a zero spacing by 1, and a NaN
    // spacing makes ITK's index-to-physical inversion print VNL's SVD complaints on stderr.
    gdcm::StringFilter text;
    text.SetFile(header.GetFile());
    const auto value = [&](std::uint16_t g, std::uint16_t e) {
      return ds.FindDataElement(gdcm::Tag(g, e)) ? trimDicom(text.ToString(gdcm::Tag(g, e))) : std::string();
    };
    checkDicomGeometryTags(file, value(0x0020, 0x0032), value(0x0020, 0x0037), value(0x0028, 0x0030));
  }
  auto io = itk::GDCMImageIO::New();
  auto reader = itk::ImageFileReader<itk::Image<std::uint16_t, 3>>::New();
  reader->SetImageIO(io);
  reader->SetFileName(file);
  try {
    QuietCerr quiet;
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
  if ((pixelBytes >= 0 && pixelBytes < expected) || (pixelBytes >= 0 && fileBytes < expected))
    throw Error(file + ": pixel data truncated (" + std::to_string(std::min(pixelBytes, fileBytes)) + " of " +
                std::to_string(expected) + " bytes)");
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
    QuietCerr quiet;
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    throw Error(file + ": cannot write image (" + std::string(e.GetDescription()) + ")");
  }
}

RawImage readVolumeImage(const std::string& file, bool meta)
{
  if (!meta)
    checkNiftiComplete(file);
  auto reader = itk::ImageFileReader<itk::Image<std::uint16_t, 4>>::New();
  if (meta)
    reader->SetImageIO(itk::MetaImageIO::New());
  else
    reader->SetImageIO(itk::NiftiImageIO::New());
  reader->SetFileName(file);
  try {
    QuietCerr quiet;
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
  detail::showLibraryMessages = show;
  itk::Object::SetGlobalWarningDisplay(show);
  gdcm::Trace::SetWarning(show);
  gdcm::Trace::SetError(show);
  gdcm::Trace::SetDebug(false);
}

} // namespace tagmesh
