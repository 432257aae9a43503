#include "tagmesh/phantom/PhantomStudy.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/phantom/Anatomy.h"
#include "tagmesh/phantom/CoilBias.h"
#include "tagmesh/phantom/ImageSynthesis.h"
#include "tagmesh/phantom/ImagingPlan.h"
#include "tagmesh/phantom/Random.h"
#include "tagmesh/phantom/ShellMesh.h"
#include "tagmesh/phantom/SubjectHeart.h"
#include "tagmesh/phantom/TruthContours.h"
#include "tagmesh/phantom/TruthMarkers.h"
#include "tagmesh/segmentation/ContourTable.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/MarkerTable.h"
#include "tagmesh/segmentation/OutputStage.h"
#include "tagmesh/segmentation/SliceImageIO.h"
#include "tagmesh/segmentation/StudyManifest.h"
#include "tagmesh/segmentation/Version.h"

#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace tagmesh::phantom {
namespace {

std::string uid(std::uint64_t seed, std::uint64_t what, std::uint64_t index = 0)
{
  return "2.25." + std::to_string(hashSeed(seed, what, index));
}

/// Renders every slice frame, in parallel over frames; deterministic (one RNG per image).
std::vector<SliceImage> renderImages(const Anatomy& anatomy, const ImagingPlan& plan, const PhantomOptions& o,
                                     const std::optional<CoilField>& coil, const Progress& progress)
{
  std::vector<SliceImage> images(plan.slices.size());
  for (std::size_t s = 0; s < plan.slices.size(); ++s) {
    images[s].geometry = plan.slices[s].geometry;
    images[s].triggerTimes = plan.triggerTimes;
    images[s].frames.resize(plan.triggerTimes.size());
  }
  const int total = static_cast<int>(plan.slices.size() * plan.triggerTimes.size());
  std::atomic<int> next{0}, done{0};
  auto work = [&](bool reporter) {
    for (int job; (job = next++) < total;) {
      const int s = job / static_cast<int>(plan.triggerTimes.size());
      const int f = job % static_cast<int>(plan.triggerTimes.size());
      auto signal = renderSignal(anatomy, plan, plan.slices[s], plan.triggerTimes[f], o.refinedSlab);
      if (coil)
        applyCoilField(*coil, plan.slices[s].geometry, signal);
      images[s].frames[f] = addNoiseAndQuantize(signal, o.snr, hashSeed(o.seed, 0x1ae6e + s, f), o.contrast);
      const int d = ++done;
      if (reporter && progress)
        progress("rendering slices", static_cast<double>(d) / total);
    }
  };
  const unsigned workers = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w)
    pool.emplace_back(work, false);
  work(true);
  for (auto& t : pool)
    t.join();
  return images;
}

/// Realism entries of subject.json, each only when its option is on (the plain file stays as it was).
std::string realismJson(const SubjectHeart& h, const ImagingPlan& plan, const PhantomOptions& o,
                        const std::optional<CoilField>& coil)
{
  auto vec = [](const Eigen::Vector3d& v) {
    return "[" + formatNumber(v[0]) + ", " + formatNumber(v[1]) + ", " + formatNumber(v[2]) + "]";
  };
  std::ostringstream j;
  if (o.misregistration > 0) {
    j << "  \"slice_shifts_mm\": {";
    for (std::size_t s = 0; s < plan.slices.size(); ++s)
      j << (s ? ", " : "") << "\"" << plan.slices[s].name << "\": " << vec(plan.slices[s].heartShift);
    j << "},\n";
  }
  if (o.smallHeart) {
    auto sph = [](const Spheroid& s) {
      return "{\"a\": " + formatNumber(s.a, 3) + ", \"b\": " + formatNumber(s.b, 3) + ", \"zc\": " + formatNumber(s.zc, 3) + "}";
    };
    j << "  \"lv_shape\": {\"endo\": " << sph(h.shape.endo) << ", \"epi\": " << sph(h.shape.epi)
      << ", \"ejection_fraction_target\": " << formatNumber(h.ejectionFraction, 3)
      << ", \"apical_squeeze\": " << formatNumber(h.apicalSqueeze, 3) << "},\n";
  }
  if (coil)
    j << "  \"coil_field\": {\"fraction\": " << formatNumber(coil->fraction, 4) << ", \"centre\": " << vec(coil->centre)
      << ", \"gradient\": " << vec(coil->gradient) << ", \"axis\": " << vec(coil->axis)
      << ", \"alpha\": " << formatNumber(coil->alpha, 6) << ", \"scale_mm\": " << formatNumber(coil->scale, 3)
      << ", \"p_min\": " << formatNumber(coil->pMin, 9) << ", \"p_max\": " << formatNumber(coil->pMax, 9) << "},\n";
  return j.str();
}

std::string subjectJson(const SubjectHeart& h, const ImagingPlan& plan, const std::vector<double>& cavityMl,
                        double myoMl, const std::string& realism)
{
  std::ostringstream j;
  auto vec = [](const Eigen::Vector3d& v) {
    return "[" + formatNumber(v[0]) + ", " + formatNumber(v[1]) + ", " + formatNumber(v[2]) + "]";
  };
  auto arr = [](const auto& a, int dec) {
    std::string s = "[";
    for (std::size_t i = 0; i < a.size(); ++i)
      s += (i ? ", " : "") + formatNumber(a[i], dec);
    return s + "]";
  };
  j << "{\n"
    << "  \"coordinates\": \"patient LPS, mm; model frame: z from apex to base, base plane z = 0\",\n"
    << "  \"model_to_scanner\": \"x = scale * rotation * M_t(W(X)) + translation\",\n"
    << "  \"scale\": " << formatNumber(h.scale, 9) << ",\n"
    << "  \"rotation_columns\": [" << vec(h.rotation.col(0)) << ", " << vec(h.rotation.col(1)) << ", "
    << vec(h.rotation.col(2)) << "],\n"
    << "  \"translation\": " << vec(h.translation) << ",\n"
    << "  \"long_axis_apex_to_base\": " << vec(h.longAxis()) << ",\n"
    << "  \"base_centre_ed\": " << vec(h.toScanner(Eigen::Vector3d::Zero())) << ",\n"
    << "  \"apex_ed\": " << vec(h.toScanner(Eigen::Vector3d(0, 0, h.apexZ()))) << ",\n"
    << "  \"tag_origin\": " << vec(plan.tagOrigin) << ",\n"
    << "  \"tag_spacing_mm\": " << formatNumber(plan.tagSpacing, 4) << ",\n"
    << "  \"variation\": {\"axial_stretch\": " << formatNumber(h.axialStretch, 9)
    << ", \"cos\": " << arr(h.cosCoef, 9) << ", \"sin\": " << arr(h.sinCoef, 9) << ", \"slope\": " << arr(h.slope, 9)
    << "},\n"
    << "  \"motion\": {\"longitudinal_shortening\": " << formatNumber(h.longitudinalShortening, 4)
    << ", \"twist_apex_deg\": " << formatNumber(h.twistApexDeg, 3) << ", \"twist_base_deg\": "
    << formatNumber(h.twistBaseDeg, 3) << ", \"end_systole_ms\": " << formatNumber(h.endSystole * h.rrInterval, 3)
    << "},\n"
    << realism << "  \"myocardial_volume_ml\": " << formatNumber(myoMl, 3) << ",\n"
    << "  \"cavity_volume_ml\": " << arr(cavityMl, 3) << "\n"
    << "}\n";
  return j.str();
}

} // namespace

SubjectHeart makeSubject(const PhantomOptions& o)
{
  SubjectHeart heart = SubjectHeart::make(o.seed, o.variation, o.rrInterval);
  if (o.smallHeart)
    heart.makeSmall();
  if (o.baseDescent)
    heart.setBaseDescent(*o.baseDescent);
  return heart;
}

PhantomSummary writePhantomStudy(const PhantomOptions& o, const fs::path& outDir, const Progress& progress)
{
  const auto t0 = std::chrono::steady_clock::now();
  o.validate();
  const SubjectHeart heart = makeSubject(o);
  const ImagingPlan plan = planImaging(heart, o);
  const Anatomy anatomy(heart, o);
  std::optional<CoilField> coil;
  if (o.coilBias > 0)
    coil = makeCoilField(plan, o.coilBias, o.seed);
  OutputStage stage(outDir);

  const std::vector<SliceImage> images = renderImages(anatomy, plan, o, coil, progress);
  StudyManifest manifest;
  manifest.rrInterval = o.rrInterval;
  manifest.endDiastolicFrame = 0;
  manifest.generator = o.toMap();
  manifest.generator["name"] = std::string("tagmesh phantom ") + TAGMESH_VERSION;
  const std::string studyUid = uid(o.seed, 1), forUid = uid(o.seed, 2);
  for (std::size_t s = 0; s < plan.slices.size(); ++s) {
    const PlannedSlice& ps = plan.slices[s];
    if (progress)
      progress("writing " + ps.name, static_cast<double>(s) / plan.slices.size());
    DicomIdentity id;
    id.studyUid = studyUid;
    id.frameOfReferenceUid = forUid;
    id.seriesUid = uid(o.seed, 3, s);
    id.seriesNumber = static_cast<int>(s) + 1;
    id.seriesDescription = std::string(o.tagged() ? "tagged " : "cine ") + toString(ps.role) + " " + ps.name;
    writeDicomSeries(images[s], id, stage.path("dicom/" + ps.name));
    writeSliceVolume(images[s], stage.path("nifti/" + ps.name + ".nii.gz"));
    StudySlice ss;
    ss.name = ps.name;
    ss.role = ps.role;
    ss.file = "nifti/" + ps.name + ".nii.gz";
    ss.dicom = "dicom/" + ps.name;
    ss.frames = o.frames;
    ss.triggerTimes = plan.triggerTimes;
    if (o.tagged()) {
      ss.tagSpacing = o.tagSpacing;
      for (const auto& f : ps.tags)
        ss.tagAngles.push_back(f.angleDeg);
    }
    manifest.slices.push_back(ss);
  }
  writeStudyManifest(manifest, stage.path("study.json"));

  // Ground truth: contours and markers per slice and frame.
  if (progress)
    progress("ground truth", 0.0);
  std::vector<ContourPoint> contours;
  std::vector<MarkerPoint> markers;
  for (std::size_t s = 0; s < plan.slices.size(); ++s) {
    const PlannedSlice& ps = plan.slices[s];
    for (int f = 0; f < o.frames; ++f)
      for (Wall w : {Wall::Endo, Wall::Epi}) {
        const TruthContour tc = truthContour(heart, ps, plan.triggerTimes[f], w);
        for (Eigen::Index k = 0; k < tc.points.rows(); ++k) {
          ContourPoint p;
          p.slice = ps.name;
          p.frame = f;
          p.label = w == Wall::Endo ? "endo" : "epi";
          p.index = static_cast<int>(k);
          p.x = tc.points.row(k).transpose();
          const Eigen::Vector3d px = ps.geometry.toPixel(p.x);
          p.u = px[0];
          p.v = px[1];
          contours.push_back(p);
        }
      }
    if (o.tagged()) {
      const auto perFrame = truthMarkers(anatomy, plan, static_cast<int>(s), plan.triggerTimes);
      for (int f = 0; f < o.frames; ++f)
        for (const TruthMarker& tm : perFrame[f]) {
          MarkerPoint m;
          m.id = tm.id;
          m.slice = ps.name;
          m.frame = f;
          m.i = tm.i;
          m.j = tm.j;
          m.kind = "grid";
          m.x = tm.x;
          const Eigen::Vector3d px = ps.geometry.toPixel(tm.x);
          m.u = px[0];
          m.v = px[1];
          markers.push_back(m);
        }
    }
    if (progress)
      progress("ground truth", static_cast<double>(s + 1) / plan.slices.size());
  }
  writeContours(contours, stage.path("truth/contours.csv"));
  writeMarkers(markers, stage.path("truth/markers.csv"));

  // True surfaces per frame (scanner coordinates) and volumes.
  const ShellMesh shell = makeShellMesh(heart.shape);
  const TriangleMesh cavity = makeCavityMesh(heart.shape);
  std::vector<double> cavityMl;
  double myoMl = 0;
  for (int f = 0; f < o.frames; ++f) {
    const double t = plan.triggerTimes[f];
    TriangleMesh m = shell.mesh;
    for (Eigen::Index i = 0; i < m.V.rows(); ++i)
      m.V.row(i) = heart.materialToScanner(shell.mesh.V.row(i).transpose(), t).transpose();
    TriangleMesh cav = cavity;
    for (Eigen::Index i = 0; i < cav.V.rows(); ++i)
      cav.V.row(i) = heart.materialToScanner(cavity.V.row(i).transpose(), t).transpose();
    cavityMl.push_back(enclosedVolume(cav) / 1000.0);
    if (f == 0)
      myoMl = enclosedVolume(m) / 1000.0;
    auto poly = toPolyData(m);
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToFloat(); // 8 um resolution at 100 mm; halves ExampleData's truth
    points->DeepCopy(poly->GetPoints());
    poly->SetPoints(points);
    auto region = vtkSmartPointer<vtkIntArray>::New();
    region->SetName("region");
    for (int r : shell.region)
      region->InsertNextValue(r);
    poly->GetPointData()->AddArray(region);
    char name[32];
    std::snprintf(name, sizeof name, "truth/surface_f%02d.vtp", f);
    writePolyData(poly, stage.path(name));
  }
  writeFileAtomically(stage.path("truth/subject.json"), subjectJson(heart, plan, cavityMl, myoMl, realismJson(heart, plan, o, coil)));
  stage.commit();

  PhantomSummary sum;
  sum.slices = static_cast<int>(plan.slices.size());
  sum.frames = o.frames;
  sum.markers = static_cast<int>(markers.size());
  sum.myocardialVolumeMl = myoMl;
  sum.edCavityMl = cavityMl.front();
  sum.esCavityMl = *std::min_element(cavityMl.begin(), cavityMl.end());
  sum.ejectionFraction = sum.edCavityMl > 0 ? 1 - sum.esCavityMl / sum.edCavityMl : 0;
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

} // namespace tagmesh::phantom
