#pragma once
// Options of the synthetic tagged-MRI study (`tagmesh phantom`). Defaults give the
// ExampleData study: 7 SA + 2 LA slices, 20 frames, 7 mm grid tags, SNR 20. The realism
// options (docs/phantom.md, "Realism options") are all off by default; `--realism high`
// turns them on together (applyRealismHigh).
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

namespace tagmesh::phantom {

enum class Contrast { Tagged, Cine }; ///< Cine: untagged bSSFP (bright blood, dark myocardium)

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
  int matrixRows = 0;           ///< image rows; 0 = same as `matrix`
  double rrInterval = 800.0;    ///< ms
  double variation = 1.0;       ///< scale of the subject's non-rigid variation (0 = generic shape)
  bool refinedSlab = true;      ///< slice profile: 12 heights where a boundary crosses the slab; false: 4
                                ///< everywhere (studies written before, ExampleData among them)

  // Realism (0 / false / unset: off, the output of the plain phantom).
  double misregistration = 0;   ///< mm: each slice's heart shifted in-plane by up to this (breath-holds)
  double coilBias = 0;          ///< coil sensitivity within 1 +/- this over the field of view
  bool papillary = false;       ///< papillary muscles and trabeculae in the LV cavity
  double epicardialFat = 0;     ///< mm: thickest epicardial fat (AV and interventricular grooves)
  Contrast contrast = Contrast::Tagged;
  bool smallHeart = false;      ///< small cavity, thick wall, apical cavity nearly closed at ES
  int bloodWashoutFrames = 0;   ///< blood tags gone (< 5 %) within this many frames, bent by flow; 0: 60 ms fade
  std::optional<double> baseDescent; ///< mm the base moves towards the apex at ES; unset: 15 % shortening

  int rows() const { return matrixRows > 0 ? matrixRows : matrix; }
  bool tagged() const { return tags && contrast == Contrast::Tagged; }

  /// Throws tagmesh::Error naming the option for nonsense values.
  void validate() const;
  /// The options as text key/values (recorded in study.json so a study can be regenerated);
  /// the realism keys appear only when they differ from their defaults; slab_profile only
  /// when refined (a study.json without it was written with 4 heights).
  std::map<std::string, std::string> toMap() const;
};

/// The `--realism high` preset: every realism effect on (misregistration 5 mm, coil bias 0.4,
/// papillary muscles, epicardial fat 6 mm, small heart, blood wash-out in 3 frames, base
/// descent 10 mm), except the options for which `given(flag)` is true (set explicitly on the
/// command line, e.g. "--misregistration"). Contrast and matrix are left as they are.
void applyRealismHigh(PhantomOptions& o, const std::function<bool(const std::string& flag)>& given);

/// "refined" / "quarters" (PhantomOptions::refinedSlab); parseSlabProfile throws tagmesh::Error
/// naming --slab-profile for anything else.
std::string slabProfileName(bool refined);
bool parseSlabProfile(const std::string& text);

/// "tagged" / "cine"; parseContrast throws tagmesh::Error naming --contrast for anything else.
std::string contrastName(Contrast c);
Contrast parseContrast(const std::string& text);

} // namespace tagmesh::phantom
