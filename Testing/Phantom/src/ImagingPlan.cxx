#include "tagmesh/phantom/ImagingPlan.h"

#include "tagmesh/phantom/Random.h"
#include "tagmesh/phantom/Degrees.h"

#include <cmath>
#include <cstdio>

namespace tagmesh::phantom {
namespace {


std::string sliceName(const char* role, int k)
{
  char buf[16];
  std::snprintf(buf, sizeof buf, "%s%02d", role, k + 1);
  return buf;
}

SliceGeometry centredGeometry(const Eigen::Vector3d& centre, const Eigen::Vector3d& eu, const Eigen::Vector3d& ev,
                              const PhantomOptions& o)
{
  SliceGeometry g;
  g.columns = o.matrix;
  g.rows = o.rows();
  g.columnSpacing = g.rowSpacing = o.pixelSize;
  g.thickness = o.sliceThickness;
  g.rowDirection = eu;
  g.columnDirection = ev;
  const double halfU = 0.5 * (g.columns - 1) * o.pixelSize, halfV = 0.5 * (g.rows - 1) * o.pixelSize;
  g.origin = centre - halfU * eu - halfV * ev;
  return g;
}

} // namespace

ImagingPlan planImaging(const SubjectHeart& h, const PhantomOptions& o)
{
  ImagingPlan plan;
  plan.tagSpacing = o.tagSpacing;
  for (int k = 0; k < o.frames; ++k)
    plan.triggerTimes.push_back(k * o.rrInterval / o.frames);
  const Eigen::Vector3d a = h.longAxis();
  // Tag origin: the LV axis at the spheroid centre, at end-diastole.
  plan.tagOrigin = h.toScanner(Eigen::Vector3d(0, 0, h.shape.endo.zc * h.axialStretch));

  // SA image axes: +u is the patient's left projected on the plane (radiological view),
  // +v points posterior; the normal u x v is +/- the long axis.
  Eigen::Vector3d eu = Eigen::Vector3d::UnitX() - a.dot(Eigen::Vector3d::UnitX()) * a;
  eu.normalize();
  Eigen::Vector3d ev = a.cross(eu);
  if (ev.y() < 0)
    ev = -ev;
  // The field of view is centred a little towards the RV and the body, not on the LV.
  const Eigen::Vector3d fovShift = h.scale * (h.rotation * Eigen::Vector3d(-12, 0, 0));
  for (int k = 0; k < o.saSlices; ++k) {
    const double z = -h.scale * (8.0 + k * o.sliceGap); // mm below the base along the axis
    const Eigen::Vector3d c = h.toScanner(Eigen::Vector3d::Zero()) + z * a + fovShift;
    PlannedSlice s;
    s.name = sliceName("SA", k);
    s.role = SliceRole::SA;
    s.geometry = centredGeometry(c, eu, ev, o);
    for (double ang : {o.tagAngle, o.tagAngle + 90.0}) {
      const double t = ang * kDeg;
      TagFamily f;
      f.angleDeg = ang;
      f.normal = -std::sin(t) * eu + std::cos(t) * ev; // lines run along cos t eu + sin t ev
      s.tags.push_back(f);
    }
    if (!o.tagged())
      s.tags.clear();
    plan.slices.push_back(s);
  }
  // LA slices: planes through the long axis, evenly spread over 180 degrees, the first one
  // through the septum and the lateral wall (four-chamber-like).
  for (int k = 0; k < o.laSlices; ++k) {
    const double beta = k * M_PI / o.laSlices;
    const Eigen::Vector3d radial = std::cos(beta) * h.rotation.col(0) + std::sin(beta) * h.rotation.col(1);
    Eigen::Vector3d lu = radial;
    if (lu.x() < 0)
      lu = -lu; // +u towards the patient's left where possible
    const Eigen::Vector3d lv = -a; // base at the top of the image, apex below
    const Eigen::Vector3d c = h.toScanner(Eigen::Vector3d(0, 0, 0.55 * h.apexZ()));
    PlannedSlice s;
    s.name = sliceName("LA", k);
    s.role = SliceRole::LA;
    s.geometry = centredGeometry(c, lu, lv, o);
    if (o.tagged()) {
      TagFamily f;
      f.angleDeg = 0.0; // tag planes perpendicular to the long axis appear as rows
      f.normal = a;
      s.tags.push_back(f);
    }
    plan.slices.push_back(s);
  }
  if (o.misregistration > 0)
    for (std::size_t k = 0; k < plan.slices.size(); ++k)
      plan.slices[k].heartShift =
          breathHoldShift(o.seed, static_cast<int>(k), plan.slices[k].geometry, o.misregistration);
  return plan;
}

Eigen::Vector3d breathHoldShift(std::uint64_t seed, int index, const SliceGeometry& g, double maxMm)
{
  Random rng(hashSeed(seed, 0xb4ea7401, static_cast<std::uint64_t>(index)));
  const double length = rng.uniform(0, maxMm), angle = rng.uniform(0, 2 * M_PI);
  return length * (std::cos(angle) * g.rowDirection + std::sin(angle) * g.columnDirection);
}

} // namespace tagmesh::phantom
