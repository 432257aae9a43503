#pragma once
// What the scanner sees at a point and time: the moving LV (myocardium, cavity, the blood
// above the base), the RV crescent that moves with it, and static surroundings (body wall
// fat and muscle, lungs, mediastinum, liver), each with its own signal, so that no single
// threshold separates the myocardium. Tags modulate the signal of the material that was at
// the point's end-diastolic position, with T1 recovery in tissue and wash-out in blood.
#include "tagmesh/phantom/ImagingPlan.h"
#include "tagmesh/phantom/SubjectHeart.h"

namespace tagmesh::phantom {

enum class Tissue { Air, Lung, Fat, Muscle, Liver, Mediastinum, Myocardium, LVBlood, RVBlood, RVWall };

struct TissueSignal {
  double signal = 0;   ///< untagged signal, myocardium = 0.35
  double fadeMs = 1e9; ///< time constant of the tag contrast (T1 recovery or blood wash-out)
};

TissueSignal tissueSignal(Tissue t);

class Anatomy {
public:
  explicit Anatomy(const SubjectHeart& heart);

  /// Tissue at scanner point x, time t; xED receives where that material was at t = 0.
  Tissue classify(const Eigen::Vector3d& x, double t, Eigen::Vector3d& xED) const;
  /// True when x lies in the LV myocardium at time t.
  bool inMyocardium(const Eigen::Vector3d& x, double t) const;

  /// Signal at x, t with the tag families of `slice` applied (no noise).
  double signal(const Eigen::Vector3d& x, double t, const ImagingPlan& plan, const PlannedSlice& slice) const;

  const SubjectHeart& heart() const { return heart_; }

private:
  Tissue staticTissue(const Eigen::Vector3d& x) const;
  const SubjectHeart& heart_;
  Eigen::Vector3d heartCentre_;
};

} // namespace tagmesh::phantom
