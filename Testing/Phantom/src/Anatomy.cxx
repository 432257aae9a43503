#include "tagmesh/phantom/Anatomy.h"

#include <algorithm>
#include <cmath>

namespace tagmesh::phantom {

TissueSignal tissueSignal(Tissue t, Contrast contrast)
{
  if (contrast == Contrast::Cine) {
    // bSSFP, roughly sqrt(T2/T1) ordered: bright blood and fat, dark myocardium; no tags.
    switch (t) {
    case Tissue::Air: return {0.0, 1e9};
    case Tissue::Lung: return {0.05, 1e9};
    case Tissue::Fat:
    case Tissue::EpicardialFat: return {0.85, 1e9};
    case Tissue::Muscle: return {0.30, 1e9};
    case Tissue::Liver: return {0.35, 1e9};
    case Tissue::Mediastinum: return {0.30, 1e9};
    case Tissue::Myocardium:
    case Tissue::RVWall:
    case Tissue::Trabecular: return {0.25, 1e9};
    case Tissue::LVBlood:
    case Tissue::RVBlood: return {0.90, 1e9};
    }
    return {0.0, 1e9};
  }
  switch (t) {
  case Tissue::Air: return {0.0, 1e9};
  case Tissue::Lung: return {0.05, 850};
  case Tissue::Fat:
  case Tissue::EpicardialFat: return {0.90, 260};
  case Tissue::Muscle: return {0.33, 850};
  case Tissue::Liver: return {0.45, 600};
  case Tissue::Mediastinum: return {0.22, 700};
  case Tissue::Myocardium: return {0.35, 850};
  case Tissue::RVWall: return {0.35, 850};
  case Tissue::Trabecular: return {0.35, 850};
  case Tissue::LVBlood: return {0.75, 60};
  case Tissue::RVBlood: return {0.75, 60};
  }
  return {0.0, 1e9};
}

Anatomy::Anatomy(const SubjectHeart& heart, const PhantomOptions& o) : heart_(heart), contrast_(o.contrast)
{
  heartCentre_ = heart.toScanner(Eigen::Vector3d(0, 0, heart.shape.endo.zc * heart.axialStretch));
  if (o.papillary)
    cavityStructures_ = makeCavityStructures(heart.shape, o.seed);
  if (o.epicardialFat > 0)
    fat_ = makeEpicardialFat(o.epicardialFat, kRVHalfWidth, o.seed);
  if (o.bloodWashoutFrames > 0)
    flow_ = makeBloodFlow(o.bloodWashoutFrames, o.rrInterval / o.frames, o.seed);
}

Tissue Anatomy::staticTissue(const Eigen::Vector3d& x) const
{
  const Eigen::Vector3d d = x - heartCentre_;
  // Body: an elliptic cylinder along the scanner S axis, centred right-posterior of the heart.
  const double bx = (d.x() + 40.0) / 170.0, by = (d.y() - 40.0) / 120.0;
  const double e = std::sqrt(bx * bx + by * by);
  if (e >= 1.0)
    return Tissue::Air;
  const double depth = (1.0 - e) * 120.0; // about the distance below the skin, mm
  if (depth < 9.0)
    return Tissue::Fat;
  if (depth < 22.0)
    return Tissue::Muscle;
  // Diaphragm dome: liver below, lower on the patient's left.
  if (d.z() < -62.0 + 0.25 * d.x() + 0.002 * d.y() * d.y())
    return Tissue::Liver;
  const Eigen::Vector3d m(d.x() + 28.0, d.y() + 4.0, d.z() - 15.0);
  if ((m.x() / 58.0) * (m.x() / 58.0) + (m.y() / 52.0) * (m.y() / 52.0) + (m.z() / 75.0) * (m.z() / 75.0) < 1.0)
    return Tissue::Mediastinum;
  return Tissue::Lung;
}

std::optional<Tissue> Anatomy::movingTissue(const Eigen::Vector3d& x, double t, Eigen::Vector3d& xED) const
{
  const SubjectHeart& h = heart_;
  const double c = h.contraction(t);
  const Eigen::Vector3d q = h.unmove(h.fromScanner(x), c); // subject frame at t = 0
  const Eigen::Vector3d X = h.unvary(q);
  const double r = std::hypot(X.x(), X.y());
  xED = h.toScanner(q);
  const LVShape::Region region = h.shape.classify(r, X.z());
  switch (region) {
  case LVShape::Region::Myocardium: return Tissue::Myocardium;
  case LVShape::Region::Cavity:
    if (cavityStructures_) {
      const WallPoint w = wallPoint(h, q, c);
      if (inCavityStructure(*cavityStructures_, w)) {
        xED = h.toScanner(wallPointAtED(w, q.z()));
        return Tissue::Trabecular;
      }
    }
    return Tissue::LVBlood;
  case LVShape::Region::AboveBase:
    if (X.z() < 30.0 && r < h.shape.endo.radiusAt(h.shape.baseZ))
      return Tissue::LVBlood; // mitral inflow / outflow tract above the base
    break;
  case LVShape::Region::Outside: break;
  }
  // RV crescent against the septum (model -x), moving with the LV.
  const double zTop = 12.0, zLow = 0.72 * h.shape.apexZ();
  if (X.z() < zTop && X.z() > zLow && X.x() < 0) {
    const double dphi = std::atan2(std::abs(X.y()), -X.x()); // 0 at the septum
    const double halfWidth = kRVHalfWidth;
    if (dphi < halfWidth) {
      const double rEpi = h.shape.epi.radiusAt(std::min(X.z(), h.shape.baseZ));
      const double taper = std::sqrt(std::clamp((X.z() - zLow) / 25.0, 0.0, 1.0));
      const double depth = 21.0 * std::cos(0.5 * M_PI * dphi / halfWidth) * taper;
      if (r > rEpi && r < rEpi + depth)
        return Tissue::RVBlood;
      if (r > rEpi && r < rEpi + depth + 3.5 && depth > 0.5)
        return Tissue::RVWall;
    }
  }
  if (fat_ && inEpicardialFat(*fat_, h.shape, r, std::atan2(X.y(), X.x()), X.z()))
    return Tissue::EpicardialFat;
  return std::nullopt;
}

Tissue Anatomy::classify(const Eigen::Vector3d& x, double t, Eigen::Vector3d& xED,
                         const Eigen::Vector3d& heartShift) const
{
  if (const auto moving = movingTissue(x - heartShift, t, xED)) {
    xED += heartShift; // the tags were laid on the heart where this breath-hold put it
    return *moving;
  }
  xED = x;
  return staticTissue(x);
}

bool Anatomy::inMyocardium(const Eigen::Vector3d& x, double t, const Eigen::Vector3d& heartShift) const
{
  Eigen::Vector3d xED;
  return classify(x, t, xED, heartShift) == Tissue::Myocardium;
}

double Anatomy::signal(const Eigen::Vector3d& x, double t, const ImagingPlan& plan, const PlannedSlice& slice) const
{
  Eigen::Vector3d xED;
  const Tissue tissue = classify(x, t, xED, slice.heartShift);
  const TissueSignal ts = tissueSignal(tissue, contrast_);
  if (ts.signal == 0.0 || slice.tags.empty())
    return ts.signal;
  double fadeMs = ts.fadeMs;
  if (flow_ && (tissue == Tissue::LVBlood || tissue == Tissue::RVBlood)) {
    // Flowing blood: faster wash-out, tag pattern carried by the flow displacement.
    const SubjectHeart& h = heart_;
    const Eigen::Vector3d q = h.fromScanner(xED - slice.heartShift);
    xED += h.scale * (h.rotation * flowDisplacement(*flow_, q, t));
    fadeMs = flow_->fadeMs;
  }
  // 1-1 SPAMM magnitude: dark lines on the tag planes, contrast depth fading as exp(-t/T).
  const double depth = std::exp(-t / fadeMs);
  double m = 1.0;
  for (const TagFamily& f : slice.tags) {
    const double u = tagCoordinate(plan, f, xED);
    m *= 1.0 - depth * (1.0 - std::abs(std::sin(M_PI * u)));
  }
  return ts.signal * m;
}

} // namespace tagmesh::phantom
