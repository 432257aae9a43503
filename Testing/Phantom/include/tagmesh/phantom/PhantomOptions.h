#pragma once
// Options of the synthetic tagged-MRI study (`tagmesh phantom`). Defaults give the
// ExampleData study: 7 SA + 2 LA slices, 20 frames, 7 mm grid tags, SNR 20.
#include <cstdint>
#include <map>
#include <string>

namespace tagmesh::phantom {

struct PhantomOptions {
  std::uint64_t seed = 1;
  double snr = 20.0;            ///< untagged myocardial signal / noise sigma (Rician)
  double tagSpacing = 7.0;      ///< mm between tag lines
  double tagAngle = 45.0;       ///< degrees: SA tag lines of family 1 against the image row axis
  int saSlices = 7;
  int laSlices = 2;
  int frames = 20;
  bool tags = true;             ///< false: untagged cine images
  double sliceThickness = 8.0;  ///< mm
  double sliceGap = 10.0;       ///< mm between SA slice centres
  double pixelSize = 1.40625;   ///< mm (in-plane, square pixels)
  int matrix = 144;             ///< image columns (144 x 1.40625 mm = 202.5 mm field of view)
  int matrixRows = 0;           ///< image rows, 0 = as many as columns
  int rows() const { return matrixRows > 0 ? matrixRows : matrix; }
  double rrInterval = 800.0;    ///< ms
  double variation = 1.0;       ///< scale of the subject's non-rigid variation (0 = generic shape)

  /// Throws tagmesh::Error naming the option for nonsense values.
  void validate() const;
  /// The options as text key/values (recorded in study.json so a study can be regenerated).
  std::map<std::string, std::string> toMap() const;
};

} // namespace tagmesh::phantom
