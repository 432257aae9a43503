#pragma once
// What the scanner sees at a point and time: the moving LV (myocardium, cavity, the blood
// above the base), the RV crescent that moves with it, and static surroundings (body wall
// fat and muscle, lungs, mediastinum, liver), each with its own signal, so that no single
// threshold separates the myocardium. Tags modulate the signal of the material that was at
// the point's end-diastolic position, with T1 recovery in tissue and wash-out in blood.
// The realism options add papillary muscles and trabeculae, epicardial fat, bSSFP (cine)
// contrast and flow-bent blood tags; a slice's breath-hold shift moves the moving anatomy only.
#include "tagmesh/phantom/BloodFlow.h"
#include "tagmesh/phantom/CavityStructures.h"
#include "tagmesh/phantom/EpicardialFat.h"
#include "tagmesh/phantom/ImagingPlan.h"
#include "tagmesh/phantom/SubjectHeart.h"

#include <optional>

namespace tagmesh::phantom {

enum class Tissue { Air, Lung, Fat, Muscle, Liver, Mediastinum, Myocardium, LVBlood, RVBlood, RVWall,
                    Trabecular, EpicardialFat };

struct TissueSignal {
  double signal = 0;   ///< untagged signal, myocardium = 0.35 (tagged contrast)
  double fadeMs = 1e9; ///< time constant of the tag contrast (T1 recovery or blood wash-out)
};

/// Tagged (spoiled gradient echo) or cine (bSSFP: blood 0.9, fat 0.85, myocardium 0.25) signal.
TissueSignal tissueSignal(Tissue t, Contrast contrast = Contrast::Tagged);

/// Half-width of the RV crescent about the septum (model -x), radians.
constexpr double kRVHalfWidth = 78.0 * M_PI / 180.0;

class Anatomy {
public:
  /// The plain phantom's anatomy; with `options`, its realism effects (seeded by options.seed).
  explicit Anatomy(const SubjectHeart& heart, const PhantomOptions& options = {});

  /// Tissue at scanner point x, time t; xED receives where that material was at t = 0. The
  /// moving anatomy appears shifted by heartShift (breath-hold), the static body does not.
  Tissue classify(const Eigen::Vector3d& x, double t, Eigen::Vector3d& xED,
                  const Eigen::Vector3d& heartShift = Eigen::Vector3d::Zero()) const;
  /// True when x lies in the LV myocardium at time t (the smooth wall: not in papillary muscles).
  bool inMyocardium(const Eigen::Vector3d& x, double t,
                    const Eigen::Vector3d& heartShift = Eigen::Vector3d::Zero()) const;

  /// Signal at x, t with the tag families and heart shift of `slice` applied (no noise).
  double signal(const Eigen::Vector3d& x, double t, const ImagingPlan& plan, const PlannedSlice& slice) const;

  const SubjectHeart& heart() const { return heart_; }
  Contrast contrast() const { return contrast_; }
  const std::optional<EpicardialFat>& epicardialFat() const { return fat_; }

private:
  std::optional<Tissue> movingTissue(const Eigen::Vector3d& x, double t, Eigen::Vector3d& xED) const;
  Tissue staticTissue(const Eigen::Vector3d& x) const;
  const SubjectHeart& heart_;
  Eigen::Vector3d heartCentre_;
  Contrast contrast_ = Contrast::Tagged;
  std::optional<CavityStructures> cavityStructures_;
  std::optional<EpicardialFat> fat_;
  std::optional<BloodFlow> flow_;
};

} // namespace tagmesh::phantom
