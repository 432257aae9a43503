#pragma once
// Private to the Segmentation module: the only place that touches ITK image IO. Plain types
// only, so that ITK's bundled Eigen never meets the system Eigen in one translation unit.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tagmesh::detail {

struct RawImage {
  std::array<std::size_t, 4> size{1, 1, 1, 1};
  std::array<double, 4> origin{0, 0, 0, 0};
  std::array<double, 4> spacing{1, 1, 1, 1};
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1}; ///< row-major 3x3, columns = image axes
  std::vector<std::uint16_t> pixels;
};

using DicomTags = std::map<std::string, std::string>; ///< "gggg|eeee" -> value

/// One 2D image (size[2] == 1) as a DICOM file with the given tags (UIDs kept as given).
void writeDicomImage(const RawImage& image, const DicomTags& tags, const std::string& file);
/// Reads one DICOM image; `tags` receives every string tag of the file. Refuses, before ITK reads
/// it, a file that is not one grey 8- or 16-bit image of at most 4096 x 4096 pixels, whose pixel
/// data is shorter than its Rows x Columns say, or without position, two unit orthogonal
/// direction cosines or two positive finite pixel spacings.
RawImage readDicomImage(const std::string& file, DicomTags& tags);
bool isDicomFile(const std::string& file);

/// 4D (x, y, 1, t) image as NIfTI (`meta` false) or MetaImage (`meta` true).
void writeVolumeImage(const RawImage& image, const std::string& file, bool meta);
RawImage readVolumeImage(const std::string& file, bool meta);

} // namespace tagmesh::detail
