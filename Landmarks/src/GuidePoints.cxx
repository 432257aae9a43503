#include "tagmesh/landmarks/GuidePoints.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

namespace tagmesh {
namespace {

struct ImagePlane {
  Eigen::Vector3d point, normal;
  double thickness = 8;
};

double parseNumber(const std::string& s, const std::string& where)
{
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size() && std::isfinite(v))
      return v;
  } catch (const std::exception&) {
  }
  throw Error(where + ": '" + s + "' is not a number");
}

std::map<std::string, ImagePlane> readSliceInfo(const std::filesystem::path& path)
{
  std::ifstream in(path);
  if (!in)
    throw Error(path.string() + ": cannot open the SliceInfo file");
  std::map<std::string, ImagePlane> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream ss(line);
    std::vector<std::string> t;
    for (std::string w; ss >> w;)
      t.push_back(w);
    if (t.empty())
      continue;
    const std::string where = path.string() + " line " + std::to_string(n);
    auto after = [&](const std::string& key, std::size_t count) {
      const auto it = std::find(t.begin(), t.end(), key);
      if (it == t.end() || static_cast<std::size_t>(t.end() - it) <= count)
        throw Error(where + ": no " + key + " with " + std::to_string(count) + " values");
      std::vector<double> v;
      for (std::size_t k = 1; k <= count; ++k)
        v.push_back(parseNumber(*(it + static_cast<std::ptrdiff_t>(k)), where + " " + key));
      return v;
    };
    const auto id = std::find(t.begin(), t.end(), "frameID:");
    if (id == t.end() || id + 1 == t.end())
      throw Error(where + ": no frameID:");
    const std::vector<double> ipp = after("ImagePositionPatient", 3), iop = after("ImageOrientationPatient", 6);
    const Eigen::Vector3d row(iop[0], iop[1], iop[2]), col(iop[3], iop[4], iop[5]);
    const Eigen::Vector3d normal = row.cross(col);
    if (!(normal.norm() > 0.5))
      throw Error(where + ": ImageOrientationPatient is not two unit directions");
    ImagePlane p{Eigen::Vector3d(ipp[0], ipp[1], ipp[2]), normal.normalized()};
    if (std::find(t.begin(), t.end(), "SliceThickness") != t.end())
      p.thickness = after("SliceThickness", 1)[0];
    out[*(id + 1)] = p;
  }
  if (out.empty())
    throw Error(path.string() + ": no image described");
  return out;
}

enum class Kind { Endo, Epi, Septum, Apex, Valve, Other };

/// The kind of a contour type; nullopt for a type no modelling tool writes.
std::optional<Kind> kindOf(const std::string& type)
{
  static const std::map<std::string, Kind> known = {
      {"SAX_LV_ENDOCARDIAL", Kind::Endo}, {"LAX_LV_ENDOCARDIAL", Kind::Endo}, {"SAX_LV_EPICARDIAL", Kind::Epi},
      {"LAX_LV_EPICARDIAL", Kind::Epi},   {"SAX_RV_SEPTUM", Kind::Septum},    {"LAX_RV_SEPTUM", Kind::Septum},
      {"APEX_POINT", Kind::Apex},         {"MITRAL_VALVE", Kind::Valve},      {"SAX_RV_FREEWALL", Kind::Other},
      {"LAX_RV_FREEWALL", Kind::Other},   {"SAX_RV_ENDOCARDIAL", Kind::Other}, {"LAX_RV_ENDOCARDIAL", Kind::Other},
      {"SAX_RV_EPICARDIAL", Kind::Other}, {"LAX_RV_EPICARDIAL", Kind::Other}, {"RV_INSERT", Kind::Other},
      {"TRICUSPID_VALVE", Kind::Other},   {"PULMONARY_VALVE", Kind::Other},   {"AORTA_VALVE", Kind::Other},
      {"AORTA_VALVE_CUT", Kind::Other},   {"LAX_LA", Kind::Other},            {"LAX_RA", Kind::Other}};
  const auto it = known.find(type);
  return it == known.end() ? std::nullopt : std::optional<Kind>(it->second);
}

struct WallPoint {
  Eigen::Vector3d x;
  double weight = 1;
};

/// The free-wall arc followed by the septal points in the direction that continues it.
std::vector<WallPoint> joined(std::vector<WallPoint> arc, std::vector<WallPoint> septum)
{
  if (arc.empty() || septum.empty()) {
    arc.insert(arc.end(), septum.begin(), septum.end());
    return arc;
  }
  if ((arc.back().x - septum.back().x).norm() < (arc.back().x - septum.front().x).norm())
    std::reverse(septum.begin(), septum.end());
  arc.insert(arc.end(), septum.begin(), septum.end());
  return arc;
}

} // namespace

GuidePoints readGuidePoints(const std::filesystem::path& file, const std::filesystem::path& sliceInfo)
{
  const std::map<std::string, ImagePlane> planes = readSliceInfo(sliceInfo);
  const CsvTable t = CsvTable::read(file);
  const std::size_t cx = t.column("x"), cy = t.column("y"), cz = t.column("z"), ctype = t.column("contour type"),
                    cid = t.column("frameID"), ctime = t.column("time frame");
  GuidePoints out;
  // (time frame, frameID) -> endo, epi arc, septum
  std::map<std::pair<int, std::string>, std::array<std::vector<WallPoint>, 3>> walls;
  const bool weighted = t.hasColumn("weight");
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    const std::string where = file.string() + " row " + std::to_string(r + 2);
    const std::string type = t.text(r, ctype), id = t.text(r, cid);
    const std::optional<Kind> k = kindOf(type);
    if (!k)
      throw Error(where + ": unknown contour type '" + type +
                  "' (LV: SAX_/LAX_LV_ENDOCARDIAL, SAX_/LAX_LV_EPICARDIAL, SAX_/LAX_RV_SEPTUM, APEX_POINT, MITRAL_VALVE)");
    const Kind kind = *k;
    const SliceRole role = type.rfind("LAX_", 0) == 0 ? SliceRole::LA : SliceRole::SA;
    const Eigen::Vector3d x(t.number(r, cx), t.number(r, cy), t.number(r, cz));
    const int frame = t.smallInteger(r, ctime);
    const double w = weighted ? t.weight(r, t.column("weight")) : 1.0;
    if (kind == Kind::Other) {
      ++out.leftOut[type];
      continue;
    }
    if (kind == Kind::Apex || kind == Kind::Valve) {
      (kind == Kind::Apex ? out.apex : out.mitralValve)[frame].push_back(x);
      continue;
    }
    const auto plane = planes.find(id);
    if (plane == planes.end())
      throw Error(where + ": frameID " + id + " is not in " + sliceInfo.string());
    const double off = std::abs((x - plane->second.point).dot(plane->second.normal));
    if (off > 0.5 * plane->second.thickness)
      throw Error(where + ": the point lies " + formatNumber(off, 1) + " mm off image " + id +
                  "'s plane (more than half its slice thickness, " + formatNumber(plane->second.thickness, 1) + " mm)");
    const auto known = out.roles.find(id);
    if (known != out.roles.end() && known->second != role)
      throw Error(where + ": image " + id + " has both SAX and LAX contours");
    out.roles[id] = role;
    walls[{frame, id}][kind == Kind::Endo ? 0 : kind == Kind::Epi ? 1 : 2].push_back({x, w});
  }
  std::map<int, std::set<std::string>> slicesOf;
  for (const auto& [key, w] : walls) {
    const std::vector<WallPoint> epi = joined(w[1], w[2]);
    for (const auto& [label, pts] : {std::make_pair(std::string("endo"), w[0]), std::make_pair(std::string("epi"), epi)})
      for (std::size_t k = 0; k < pts.size(); ++k) {
        ContourPoint p;
        p.slice = key.second;
        p.frame = key.first;
        p.label = label;
        p.index = static_cast<int>(k);
        p.x = pts[k].x;
        p.weight = pts[k].weight;
        out.contours.push_back(p);
      }
    slicesOf[key.first].insert(key.second);
  }
  if (slicesOf.empty())
    throw Error(file.string() + ": no LV contour (SAX_/LAX_LV_ENDOCARDIAL or EPICARDIAL)");
  out.firstFrame = slicesOf.begin()->first;
  const std::size_t n = slicesOf.begin()->second.size();
  if (n < 3)
    throw Error(file.string() + ": LV contours on " + std::to_string(n) + " images at time frame " +
                std::to_string(out.firstFrame) + "; a fit needs at least 3");
  return out;
}

} // namespace tagmesh
