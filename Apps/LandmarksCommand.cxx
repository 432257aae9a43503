// `tagmesh landmarks`: paired landmarks from contours (TagMesh's or another tool's) and a
// generic model.
#include "Commands.h"

#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/SurfaceValidation.h"
#include "tagmesh/landmarks/ExternalContours.h"
#include "tagmesh/landmarks/LandmarkPairing.h"
#include "tagmesh/landmarks/LandmarkPointSets.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace tagmesh::app {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json frameJson(const LVFrame& f)
{
  return {{"base", vec(f.base)}, {"axis_apex_to_base", vec(f.axis)}, {"reference", vec(f.reference)},
          {"apex", vec(f.apex())}, {"length_mm", f.length}, {"length_known", f.lengthKnown}};
}

// "name=value" pairs from the command line.
std::pair<std::string, std::string> splitPair(const std::string& s, const std::string& option)
{
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
    throw Error(option + " " + s + ": expected NAME=VALUE");
  return {s.substr(0, eq), s.substr(eq + 1)};
}

} // namespace

void addLandmarksCommand(CLI::App& app, const GlobalOptions& global)
{
  auto* cmd = app.add_subcommand(
      "landmarks", "Paired landmarks: image contours sampled evenly, the generic model cut by the corresponding\n"
                   "planes and sampled the same way (model point i <-> image point i)\n"
                   "Example: tagmesh landmarks --contours seg/contours.csv --model ExampleData/lv_model.vtp -o lm");
  struct Args {
    std::string contours, model, out, mapping;
    std::vector<std::string> columns, labels, roles;
    int frame = 0;
    LandmarkOptions o;
    std::vector<double> imageReference, modelReference;
    bool noApex = false, json = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--contours", a->contours, "Contour table: contours.csv, or another tool's CSV/TSV (see --mapping)")
      ->required();
  cmd->add_option("--model", a->model, "Generic model: closed myocardial surface (.vtp .vtk .stl .obj .ply)")->required();
  cmd->add_option("-o,--output", a->out, "Output folder")->required();
  cmd->add_option("--frame", a->frame, "Frame of the contours to use")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--mapping", a->mapping, "JSON column/label/role mapping of a foreign contour table (docs/formats.md)");
  cmd->add_option("--column", a->columns, "Column mapping FIELD=COLUMN (x, y, z, slice, label, frame, index, weight)");
  cmd->add_option("--label", a->labels, "Label mapping VALUE=endo|epi");
  cmd->add_option("--role", a->roles, "Slice role SLICE=SA|LA (default: from the planes' orientation)");
  cmd->add_option("--sa-points", a->o.shortAxisPoints, "Landmarks per short-axis contour")
      ->check(CLI::Range(3, 10000))
      ->capture_default_str();
  cmd->add_option("--la-points", a->o.longAxisPoints, "Landmarks per long-axis contour")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  cmd->add_flag("--no-apex", a->noApex, "No apex landmark from the long-axis slices");
  cmd->add_option("--image-reference", a->imageReference,
                  "Direction of angle 0 in the image, patient mm (e.g. towards the RV); default patient +x")
      ->expected(3);
  cmd->add_option("--model-reference", a->modelReference,
                  "The same anatomical direction in the model's frame; default model +x")
      ->expected(3);
  cmd->add_flag("--json", a->json, "Print the summary as JSON");
  cmd->callback([a, &global]() {
    refuseOutputOverInputs(a->out, {a->contours, a->model, a->mapping});
    ContourColumns columns = a->mapping.empty() ? ContourColumns{} : readContourColumns(a->mapping);
    for (const std::string& s : a->columns) {
      const auto [field, column] = splitPair(s, "--column");
      std::string* f = columns.field(field);
      if (!f)
        throw Error("--column " + s + ": unknown field '" + field + "' (x, y, z, slice, label, frame, index, weight)");
      *f = column;
    }
    for (const std::string& s : a->labels) {
      const auto [value, label] = splitPair(s, "--label");
      if (label != "endo" && label != "epi")
        throw Error("--label " + s + ": must map to endo or epi");
      columns.labels[value] = label;
    }
    for (const std::string& s : a->roles) {
      const auto [slice, role] = splitPair(s, "--role");
      columns.roles[slice] = parseSliceRole(role, "--role " + s);
    }
    a->o.apex = !a->noApex;
    if (!a->imageReference.empty())
      a->o.imageReference = Eigen::Vector3d(a->imageReference[0], a->imageReference[1], a->imageReference[2]);
    if (!a->modelReference.empty())
      a->o.modelReference = Eigen::Vector3d(a->modelReference[0], a->modelReference[1], a->modelReference[2]);
    const std::vector<SliceContours> slices =
        groupSliceContours(readExternalContours(a->contours, columns), a->frame, columns.roles);
    const TriangleMesh model = readTriangleMesh(a->model);
    requireClosedSurface(model, a->model);
    const LandmarkSet set = pairLandmarks(slices, model.V, model.F, a->o);

    OutputStage stage(a->out);
    writeLandmarks(set.pairs, stage.path("landmarks.csv"));
    writeLandmarkPointSets(set.pairs, stage.path("landmarks_image.vtp"), stage.path("landmarks_model.vtp"));
    nlohmann::json planes = nlohmann::json::array();
    int sa = 0, la = 0;
    for (const auto& p : set.planes) {
      (p.role == SliceRole::SA ? sa : la)++;
      planes.push_back({{"slice", p.slice}, {"role", toString(p.role)}, {"relative_position", p.relativePosition},
                        {"image_point", vec(p.imagePoint)}, {"image_normal", vec(p.imageNormal)},
                        {"model_point", vec(p.modelPoint)}, {"model_normal", vec(p.modelNormal)}});
    }
    const nlohmann::json summary = {{"contours", a->contours}, {"model", a->model}, {"frame", a->frame},
                                    {"landmarks", set.pairs.size()}, {"short_axis_slices", sa},
                                    {"long_axis_slices", la}, {"image_frame", frameJson(set.imageFrame)},
                                    {"model_frame", frameJson(set.modelFrame)}, {"planes", planes}};
    writeFileAtomically(stage.path("landmarks.json"), summary.dump(2) + "\n");
    stage.commit();
    if (global.quiet)
      return;
    if (a->json) {
      std::cout << summary.dump(2) << "\n";
      return;
    }
    std::cout << set.pairs.size() << " landmark pairs from " << sa << " short-axis and " << la
              << " long-axis slices -> " << a->out << "/landmarks.csv\n";
  });
}

} // namespace tagmesh::app
