// `tagmesh sculpt`: grayscale-texture deformation. A region chosen on screen (a polygon in
// window pixels for a camera, or a mask image) is blurred into weights; every vertex the
// camera sees moves by weight * D. Writes the sculpted surface with its weights, the mask, the
// weights, a shaded preview, and optionally the blur comparison table.
#include "Commands.h"
#include "MeshViews.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/ScreenMask.h"
#include "tagmesh/deformation/TextureDeformation.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <nlohmann/json.hpp>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <chrono>
#include <iostream>

namespace tagmesh::app {
namespace {

// The preview's colours: colour = diffuse * (1 - I) + source * I, I the weight of the vertex.
const Eigen::Vector3d kDiffuse(0.87, 0.74, 0.66), kSource(0.85, 0.10, 0.12);

vtkSmartPointer<vtkActor> weightedActor(const TriangleMesh& mesh, const Eigen::VectorXd& weight)
{
  auto poly = toPolyData(mesh);
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("preview");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(mesh.V.rows());
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    const Eigen::Vector3d c = kDiffuse * (1 - weight(i)) + kSource * weight(i);
    for (int k = 0; k < 3; ++k)
      colours->SetComponent(i, k, std::round(255 * c(k)));
  }
  poly->GetPointData()->SetScalars(colours);
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(poly);
  normals->SplittingOff();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

// Before (left) and after (right), both seen through the sculpting camera.
void renderPreview(const TriangleMesh& before, const TextureDeformation& r, const ViewCamera& c,
                   const std::filesystem::path& png)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(2 * c.width, c.height);
  const TriangleMesh* meshes[] = {&before, &r.mesh};
  for (int k = 0; k < 2; ++k) {
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetViewport(0.5 * k, 0, 0.5 * (k + 1), 1);
    renderer->SetBackground(1, 1, 1);
    renderer->AddActor(weightedActor(*meshes[k], r.weight));
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetPosition(c.position.data());
    cam->SetFocalPoint(c.focalPoint.data());
    cam->SetViewUp(c.viewUp.data());
    cam->SetViewAngle(c.viewAngleDeg);
    renderer->ResetCameraClippingRange();
    window->AddRenderer(renderer);
  }
  writeWindowPng(window, png);
}

// Without a camera: from +z of the mesh's bounding box centre, far enough to see all of it.
ViewCamera defaultCamera(const TriangleMesh& mesh, int width, int height, double angleDeg)
{
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  ViewCamera c;
  c.focalPoint = 0.5 * (lo + hi);
  const double radius = 0.5 * (hi - lo).norm();
  c.position = c.focalPoint + Eigen::Vector3d(0, 0, 1.1 * radius / std::sin(angleDeg * M_PI / 360.0));
  c.viewUp = {0, 1, 0};
  c.viewAngleDeg = angleDeg;
  c.width = width;
  c.height = height;
  return c;
}

Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

nlohmann::json measuresJson(const TextureDeformationMeasures& m)
{
  return {{"requested", m.requested},
          {"max_displacement", m.maxDisplacement},
          {"reached_fraction", m.requested > 0 ? m.maxDisplacement / m.requested : 0.0},
          {"moved_vertices", m.movedVertices},
          {"max_gradient", m.maxGradient},
          {"max_crease_deg", m.maxCreaseDeg}};
}

} // namespace

void addSculptCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand(
      "sculpt",
      "Grayscale-texture deformation: a region chosen on screen (polygon in window pixels for a camera, or a\n"
      "mask image) is blurred into weights W; every vertex the camera sees moves by W * D\n"
      "Example: tagmesh sculpt --mesh ../shared/data/fran_cut.vtk --camera-position 0.3276 -0.1163 -0.2564\n"
      "           --focal-point 0.0527 -0.1295 -0.0574 --view-up -0.0225 0.9991 0.0349 --window 300 300\n"
      "           --polygon 62 150 112 142 122 195 80 210 --along-normal 0.006 -o cheek");
  struct Args {
    std::string mesh, out, mask, blur = "gaussian";
    std::vector<double> position, focal, up, polygon, move;
    std::vector<int> window{600, 600};
    double angle = 30, alongNormal = 0;
    int kernel = 13, iterations = 20;
    bool all = false, compare = false, json = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--mesh", a->mesh, "Surface (.vtp .vtk .stl .obj .ply), in its own units")->required();
  cmd->add_option("--camera-position", a->position, "Camera position (x y z); default: looking down -z at the mesh")
      ->expected(3);
  cmd->add_option("--focal-point", a->focal, "Camera focal point (x y z); default: the mesh's centre")->expected(3);
  cmd->add_option("--view-up", a->up, "Camera view up (x y z)")->expected(3);
  cmd->add_option("--view-angle", a->angle, "Vertical view angle, degrees")
      ->check(CLI::Range(0.1, 179.0))
      ->capture_default_str();
  cmd->add_option("--window", a->window, "Window size, pixels (width height)")
      ->expected(2)
      ->check(CLI::Range(1, 16384))
      ->capture_default_str();
  auto* polygon = cmd->add_option("--polygon", a->polygon,
                                  "Region: polygon vertices in window pixels, x y pairs, origin top-left, y down");
  auto* mask = cmd->add_option("--mask", a->mask, "Region: a mask image instead (grey or colour; white = 1)");
  polygon->excludes(mask);
  cmd->add_option("--blur", a->blur, "Blur of the mask: mean, gaussian, median or none")
      ->check(CLI::IsMember({"mean", "gaussian", "median", "none"}))
      ->capture_default_str();
  cmd->add_option("--kernel", a->kernel, "Blur kernel size, pixels (odd)")->check(CLI::Range(3, 255))->capture_default_str();
  cmd->add_option("--iterations", a->iterations, "Blur passes")->check(CLI::Range(0, 1000))->capture_default_str();
  auto* move = cmd->add_option("--move", a->move, "D: one displacement for every vertex (x y z, mesh units)")->expected(3);
  auto* normal = cmd->add_option("--along-normal", a->alongNormal,
                                 "D: this distance along each vertex normal, towards the camera (negative: away)");
  move->excludes(normal);
  cmd->add_flag("--all-vertices", a->all, "Move hidden vertices too");
  cmd->add_flag("--compare-blurs", a->compare,
                "Also write blur_comparison.csv: mean, gaussian and median at 20 and 40 passes");
  cmd->add_option("-o,--output", a->out, "Output folder")->required();
  cmd->add_flag("--json", a->json, "Print the summary as JSON");
  cmd->callback([a, &global, polygon, mask, move, normal]() {
    refuseOutputOverInputs(a->out, {a->mesh, a->mask});
    if (polygon->count() == 0 && mask->count() == 0)
      throw Error("sculpt: give the region as --polygon or --mask");
    if (move->count() == 0 && normal->count() == 0)
      throw Error("sculpt: give D as --move or --along-normal");
    if (polygon->count() && (a->polygon.size() < 6 || a->polygon.size() % 2))
      throw Error("--polygon: " + std::to_string(a->polygon.size()) + " numbers; give x y pairs of at least 3 vertices");
    for (double x : a->move)
      if (!std::isfinite(x))
        throw Error("--move: the displacement must be three finite numbers");
    if (!std::isfinite(a->alongNormal))
      throw Error("--along-normal: the distance must be a finite number");
    if (a->kernel % 2 == 0)
      throw Error("--kernel: " + std::to_string(a->kernel) + " is even; the blur needs an odd size");
    const auto t0 = std::chrono::steady_clock::now();
    const TriangleMesh mesh = readTriangleMesh(a->mesh);
    ViewCamera camera = defaultCamera(mesh, a->window[0], a->window[1], a->angle);
    if (!a->focal.empty())
      camera.focalPoint = vec3(a->focal);
    if (!a->position.empty())
      camera.position = vec3(a->position);
    if (!a->up.empty())
      camera.viewUp = vec3(a->up);
    validateCamera(camera);
    FloatImage regionMask;
    if (!a->mask.empty()) {
      regionMask = readMaskImage(a->mask);
    } else {
      std::vector<Eigen::Vector2d> poly;
      for (std::size_t k = 0; k + 1 < a->polygon.size(); k += 2)
        poly.emplace_back(a->polygon[k], a->polygon[k + 1]);
      regionMask = polygonMask(poly, camera.width, camera.height);
    }
    TextureDeformationOptions o;
    o.alongNormal = normal->count() > 0;
    o.magnitude = a->alongNormal;
    if (!a->move.empty())
      o.displacement = vec3(a->move);
    o.visibleOnly = !a->all;
    const double requested = o.alongNormal ? std::abs(o.magnitude) : o.displacement.norm();
    const MaskBlur blur = parseMaskBlur(a->blur);
    const FloatImage weights = blurMask(regionMask, blur, a->kernel, a->iterations);
    const TextureDeformation r = textureDeformation(mesh, weights, camera, o);
    const TextureDeformationMeasures m = measureTextureDeformation(mesh, r, requested);
    const auto t1 = std::chrono::steady_clock::now();
    if (m.movedVertices == 0)
      throw Error("sculpt: the region covers no vertex the camera sees (check the camera and the polygon)");

    OutputStage stage(a->out);
    auto poly = toPolyData(r.mesh);
    auto w = vtkSmartPointer<vtkDoubleArray>::New();
    w->SetName("weight");
    w->SetNumberOfValues(r.weight.size());
    for (Eigen::Index i = 0; i < r.weight.size(); ++i)
      w->SetValue(i, r.weight(i));
    poly->GetPointData()->AddArray(w);
    writePolyData(poly, stage.path("sculpted.vtp"));
    writeMaskImage(regionMask, stage.path("mask.png"));
    writeMaskImage(weights, stage.path("weights.png"));
    nlohmann::json table = nlohmann::json::array();
    if (a->compare) {
      CsvTable csv({"blur", "iterations", "requested", "max_displacement", "reached_fraction", "moved_vertices",
                    "max_gradient", "max_crease_deg"});
      for (MaskBlur b : {MaskBlur::Mean, MaskBlur::Gaussian, MaskBlur::Median})
        for (int it : {20, 40}) {
          const TextureDeformation rb = textureDeformation(mesh, blurMask(regionMask, b, a->kernel, it), camera, o);
          const TextureDeformationMeasures mb = measureTextureDeformation(mesh, rb, requested);
          nlohmann::json row = measuresJson(mb);
          row["blur"] = maskBlurName(b);
          row["iterations"] = it;
          table.push_back(row);
          csv.addRow({maskBlurName(b), std::to_string(it), formatNumber(mb.requested, 6),
                      formatNumber(mb.maxDisplacement, 6), formatNumber(row["reached_fraction"].get<double>(), 4),
                      std::to_string(mb.movedVertices), formatNumber(mb.maxGradient, 4),
                      formatNumber(mb.maxCreaseDeg, 2)});
        }
      csv.write(stage.path("blur_comparison.csv"));
    }
    const bool rendered = canRender();
    if (rendered)
      renderPreview(mesh, r, camera, stage.path("preview.png"));
    auto v3 = [](const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
    nlohmann::json s = {
        {"mesh", a->mesh},
        {"vertices", mesh.V.rows()},
        {"camera",
         {{"position", v3(camera.position)}, {"focal_point", v3(camera.focalPoint)}, {"view_up", v3(camera.viewUp)},
          {"view_angle_deg", camera.viewAngleDeg}, {"window", {camera.width, camera.height}}}},
        {"blur", {{"kind", a->blur}, {"kernel", a->kernel}, {"iterations", a->iterations}}},
        {"displacement", o.alongNormal ? nlohmann::json{{"along_normal", o.magnitude}}
                                       : nlohmann::json{{"vector", v3(o.displacement)}}},
        {o.visibleOnly ? "visible_vertices" : "vertices_in_view", std::count(r.visible.begin(), r.visible.end(), true)},
        {"visible_only", o.visibleOnly},
        {"result", measuresJson(m)},
        {"seconds", std::chrono::duration<double>(t1 - t0).count()}};
    if (a->compare)
      s["blur_comparison"] = table;
    writeFileAtomically(stage.path("sculpt.json"), s.dump(2) + "\n");
    stage.commit();
    if (global.quiet)
      return;
    if (a->json) {
      std::cout << s.dump(2) << "\n";
      return;
    }
    std::cout << "sculpted " << m.movedVertices << " of " << mesh.V.rows() << " vertices ("
              << std::count(r.visible.begin(), r.visible.end(), true) << (o.visibleOnly ? " visible" : " in view")
              << "): largest move " << formatNumber(m.maxDisplacement, 6) << " of "
              << formatNumber(requested, 6) << " requested, steepest slope " << formatNumber(m.maxGradient, 3)
              << " -> " << (std::filesystem::path(a->out) / "sculpted.vtp").string() << "\n";
    if (a->compare) {
      std::cout << "blur      passes  reached   max slope  max crease\n";
      for (const auto& row : table) {
        std::string b = row["blur"].get<std::string>();
        b.resize(9, ' ');
        std::cout << b << " " << row["iterations"] << "      " << formatNumber(100 * row["reached_fraction"].get<double>(), 1)
                  << " %    " << formatNumber(row["max_gradient"].get<double>(), 3) << "      "
                  << formatNumber(row["max_crease_deg"].get<double>(), 1) << " deg\n";
      }
    }
    if (!rendered)
      std::cout << "no preview: no X display (run under xvfb-run)\n";
  });
}

} // namespace tagmesh::app
