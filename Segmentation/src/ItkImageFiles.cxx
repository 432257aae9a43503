#include "ItkImageFiles.h"

#include "DirectionCosines.h"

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
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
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

// The trimmed text of the DICOM element (group, element); empty when absent.
using DicomText = std::function<std::string(std::uint16_t, std::uint16_t)>;

std::string tagName(std::uint16_t g, std::uint16_t e)
{
  char buf[16];
  std::snprintf(buf, sizeof buf, "(%04X,%04X)", g, e);
  return buf;
}

// A whole, non-negative number (US or IS), or `fallback` when the element is absent or empty.
long long wholeNumberTag(const std::string& file, const DicomText& value, std::uint16_t g, std::uint16_t e,
                         const char* name, long long fallback)
{
  const std::string v = value(g, e);
  if (v.empty())
    return fallback;
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(v.c_str(), &end, 10);
  if (errno || n < 0 || end == v.c_str() || std::strspn(end, " ") != std::strlen(end))
    throw Error(file + ": " + name + " " + tagName(g, e) + " '" + v + "' is not a whole non-negative number");
  return n;
}

// Numbers of a multi-valued DS ("a\b\c"); NaN for a value that is not a number.
std::vector<double> dicomNumbers(const std::string& text)
{
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, '\\');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    out.push_back(end != item.c_str() && std::strspn(end, " ") == std::strlen(end) ? v : std::nan(""));
  }
  return out;
}

constexpr long long kMaxImageSide = 4096; // cardiac MR is at most 512 or so; 4096^2 x 16 bit is 32 MB a frame

// The pixel format, before ITK sees it: GDCM prints lines of its own for a BitsAllocated it cannot
// read, and TagMesh reads one grey 8- or 16-bit image per file. Returns BitsAllocated.
long long checkDicomPixelFormat(const std::string& file, const DicomText& value)
{
  const long long bits = wholeNumberTag(file, value, 0x0028, 0x0100, "BitsAllocated", 0);
  if (bits != 8 && bits != 16)
    throw Error(file + ": BitsAllocated (0028,0100) is " + (bits ? std::to_string(bits) : "absent") +
                ", expected 8 or 16");
  const long long stored = wholeNumberTag(file, value, 0x0028, 0x0101, "BitsStored", bits);
  if (stored < 1 || stored > bits)
    throw Error(file + ": BitsStored (0028,0101) is " + std::to_string(stored) + ", expected 1 to BitsAllocated (" +
                std::to_string(bits) + ")");
  const long long samples = wholeNumberTag(file, value, 0x0028, 0x0002, "SamplesPerPixel", 1);
  if (samples != 1)
    throw Error(file + ": SamplesPerPixel (0028,0002) is " + std::to_string(samples) + ", expected 1 (a grey image)");
  const long long frames = wholeNumberTag(file, value, 0x0028, 0x0008, "NumberOfFrames", 1);
  if (frames != 1)
    throw Error(file + ": NumberOfFrames (0028,0008) is " + std::to_string(frames) +
                ", expected 1 (multi-frame DICOM is not supported: one image per file)");
  return bits;
}

// The image size, before ITK sees it: GDCMImageIO::Read aborts the process (an assertion) when
// Rows x Columns x BitsAllocated/8 is more than the pixel data holds, and a size beyond any MR
// image would be allocated before anything is read. One grey sample of `bits` bits a pixel.
void checkDicomImageSize(const std::string& file, const DicomText& value, long long bits, long long pixelBytes)
{
  long long side[2];
  const std::pair<std::uint16_t, const char*> tags[2] = {{0x0010, "Rows"}, {0x0011, "Columns"}};
  for (int k = 0; k < 2; ++k) {
    side[k] = wholeNumberTag(file, value, 0x0028, tags[k].first, tags[k].second, 0);
    if (side[k] < 1 || side[k] > kMaxImageSide)
      throw Error(file + ": " + tags[k].second + " " + tagName(0x0028, tags[k].first) + " is " +
                  (side[k] ? std::to_string(side[k]) : "absent") + ", expected 1 to " + std::to_string(kMaxImageSide));
  }
  const long long bytes = bits / 8;
  const long long need = side[0] * side[1] * bytes;
  if (pixelBytes >= 0 && pixelBytes < need)
    throw Error(file + ": pixel data (7FE0,0010) holds " + std::to_string(pixelBytes) + " bytes, Rows x Columns x " +
                "BitsAllocated/8 x SamplesPerPixel = " + std::to_string(side[0]) + " x " + std::to_string(side[1]) +
                " x " + std::to_string(bytes) + " x 1 needs " + std::to_string(need) +
                " (a truncated file, or wrong Rows (0028,0010) and Columns (0028,0011))");
}

// A slice needs its position, orientation (two unit, orthogonal direction cosines) and two
// positive finite pixel spacings. The strings are checked before ITK reads them: GDCM replaces a
// zero spacing by 1, a zero ImageOrientationPatient reaches us from ITK as a valid orientation,
// and a NaN spacing makes ITK's index-to-physical inversion print VNL's SVD complaints on stderr.
void checkDicomGeometryTags(const std::string& file, const std::string& position, const std::string& orientation,
                            const std::string& spacing)
{
  if (position.empty() || orientation.empty())
    throw Error(file + ": missing ImagePositionPatient or ImageOrientationPatient");
  if (spacing.empty())
    throw Error(file + ": missing PixelSpacing");
  const std::vector<double> s = dicomNumbers(spacing);
  if (!(s.size() >= 2 && std::isfinite(s[0]) && std::isfinite(s[1]) && s[0] > 0 && s[1] > 0))
    throw Error(file + ": PixelSpacing (0028,0030) '" + spacing + "' is not two positive numbers");
  const std::vector<double> o = dicomNumbers(orientation);
  const std::string fault = o.size() == 6 ? directionCosinesFault(&o[0], &o[3]) : "not six numbers";
  if (!fault.empty())
    throw Error(file + ": ImageOrientationPatient (0020,0037) '" + orientation +
                "' is not two unit, orthogonal direction cosines (" + fault + ")");
}

// Bytes the file holds for its pixel data; -1 when encapsulated (compressed: no plain length).
long long pixelDataBytes(const std::string& file, const gdcm::DataSet& ds)
{
  const gdcm::Tag pixelData(0x7fe0, 0x0010);
  // ITK fills an image without pixel data with zeros (GDCM only warns).
  if (!ds.FindDataElement(pixelData))
    throw Error(file + ": no pixel data (7FE0,0010)");
  const gdcm::ByteValue* bytes = ds.GetDataElement(pixelData).GetByteValue();
  if (!bytes)
    return -1;
  // GDCM may keep the declared length of a cut-off element: the file size bounds what it holds.
  std::error_code ec;
  const auto fileBytes = std::filesystem::file_size(file, ec);
  const long long length = bytes->GetLength();
  return ec ? length : std::min(length, static_cast<long long>(fileBytes));
}

// Everything ITK must not see, read with GDCM alone.
void checkDicomHeader(const std::string& file)
{
  gdcm::Reader header;
  header.SetFileName(file.c_str());
  if (!header.Read())
    throw Error(file + ": not a readable DICOM file (corrupt or truncated)");
  const gdcm::DataSet& ds = header.GetFile().GetDataSet();
  gdcm::StringFilter text;
  text.SetFile(header.GetFile());
  const DicomText value = [&](std::uint16_t g, std::uint16_t e) {
    return ds.FindDataElement(gdcm::Tag(g, e)) ? trimDicom(text.ToString(gdcm::Tag(g, e))) : std::string();
  };
  const long long bits = checkDicomPixelFormat(file, value);
  checkDicomImageSize(file, value, bits, pixelDataBytes(file, ds));
  checkDicomGeometryTags(file, value(0x0020, 0x0032), value(0x0020, 0x0037), value(0x0028, 0x0030));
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
  checkDicomHeader(file);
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
  return fromItk<3>(reader->GetOutput());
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
