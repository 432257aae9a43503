#include "HtmlReport.h"
#include "SliceConfidenceJson.h"

#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"
#include "tagmesh/segmentation/OutputStage.h"

#include <fstream>
#include <iterator>
#include <sstream>

namespace tagmesh::app {
namespace {

std::string base64(const std::string& bytes)
{
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6)
      out += table[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size())
      v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string escape(const std::string& s)
{
  std::string out;
  for (char c : s)
    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  return out;
}

std::string figure(const ReportImage& im)
{
  std::ifstream in(im.png, std::ios::binary);
  if (!in)
    throw Error(im.png.string() + ": cannot read the picture for the report");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "<figure><img alt=\"" + escape(im.caption) + "\" src=\"data:image/png;base64," + base64(bytes) +
         "\"><figcaption>" + escape(im.caption) + "</figcaption></figure>\n";
}

std::string number(const nlohmann::json& j, int decimals)
{
  return j.is_number() ? formatNumber(j.get<double>(), decimals) : escape(j.dump());
}

std::string row(const std::string& name, const std::string& value)
{
  return "<tr><th>" + escape(name) + "</th><td>" + value + "</td></tr>\n";
}

} // namespace

void writeHtmlReport(const ReportContent& c, const std::filesystem::path& html)
{
  const nlohmann::json& s = c.summary;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>TagMesh fit report</title>\n"
       "<style>body{font-family:sans-serif;margin:2em;max-width:1300px}table{border-collapse:collapse;margin:1em 0}"
       "th,td{border:1px solid #ccc;padding:4px 10px;text-align:left}th{background:#f3f3f3}"
       "figure{display:inline-block;margin:6px;text-align:center}figure img{max-width:400px}"
       "figcaption{font-size:90%;color:#444}</style>\n</head>\n<body>\n<h1>TagMesh fit report</h1>\n";
  h << "<h2>Summary</h2>\n<table>\n";
  if (s.contains("study"))
    h << row("study", escape(s["study"].get<std::string>()));
  if (s.contains("contours"))
    h << row("contours", escape(s["contours"].get<std::string>()));
  h << row("frame", std::to_string(s.value("frame", 0)));
  if (s.contains("unsure_slices") && !s["unsure_slices"].empty())
    h << row("unsure slices (confidence, weakest term): check their pictures",
             escape(unsureSlicesText(s["unsure_slices"])));
  h << row("generic model", escape(s["model"]["file"].get<std::string>()) + " (" +
                                std::to_string(s["model"]["vertices"].get<long>()) + " vertices" +
                                (s["model"]["remeshed"].get<bool>() ? ", remeshed" : "") + ")");
  h << row("landmarks", std::to_string(s["landmarks"].get<long>()));
  h << row("landmark residual, max / mean (mm)", number(s["landmark_residual_mm"]["max"], 4) + " / " +
                                                      number(s["landmark_residual_mm"]["mean"], 5));
  h << row("radius ratio, fitted: mean / min", number(s["quality"]["mean"], 3) + " / " + number(s["quality"]["min"], 3));
  h << row("radius ratio, TPS baseline: mean / min",
           number(s["tps"]["quality"]["mean"], 3) + " / " + number(s["tps"]["quality"]["min"], 3));
  if (s.contains("distance_to_truth_mm")) {
    h << row("distance to the true surface, fitted: mean / Hausdorff (mm)",
             number(s["distance_to_truth_mm"]["mean"], 3) + " / " + number(s["distance_to_truth_mm"]["hausdorff"], 2));
    h << row("distance to the true surface, TPS: mean / Hausdorff (mm)",
             number(s["tps"]["distance_to_truth_mm"]["mean"], 3) + " / " +
                 number(s["tps"]["distance_to_truth_mm"]["hausdorff"], 2));
  }
  if (s.contains("fem")) {
    const auto& f = s["fem"];
    h << row("FEM mesh", std::to_string(f["tetrahedra"].get<long>()) + " tetrahedra, " +
                             std::to_string(f["nodes"].get<long>()) + " nodes, min dihedral " +
                             number(f["min_dihedral_deg"], 1) + "&deg;, max radius-edge ratio " +
                             number(f["max_radius_edge_ratio"], 2) + ", " + number(f["volume_ml"], 1) + " mL");
    if (f.contains("markers"))
      h << row("markers in the FEM mesh", std::to_string(f["markers"]["inside_tets"].get<long>()) + " of " +
                                              std::to_string(f["markers"]["ids"].get<long>()) + " ids inside");
  }
  if (s.contains("slice_correction")) {
    const auto& c = s["slice_correction"];
    h << row(c.value("method", "crossings") == "centre line"
                 ? "slice shifts (breath-hold correction onto the SA centres' line): largest; centres to the line "
                   "rms before / after (mm)"
                 : "slice shifts (breath-hold correction): largest; SA-LA crossings rms before / after (mm)",
             number(c["largest_shift_mm"], 2) + "; " + number(c["rms_before_mm"], 2) + " / " +
                 number(c["rms_after_mm"], 2) +
                 (c.contains("realignment")
                      ? "; refined against the fit in " + std::to_string(c["realignment"]["rounds"].get<int>()) +
                            " rounds"
                      : std::string()));
  }
  h << row("folds of the fitted surface (self-intersecting / flipped triangles), landmark weight",
           std::to_string(s["folds"]["fitted"]["self_intersecting_triangles"].get<int>()) + " / " +
               std::to_string(s["folds"]["fitted"]["flipped_triangles"].get<int>()) + ", " +
               number(s["landmark_weight"], 3));
  h << "</table>\n";
  if (s.contains("cross_validation")) {
    // Each SA slice left out of the fit: how far its contours lie from that fit.
    h << "<h2>Cross-validation</h2>\n<p>Each SA slice left out of the fit in turn; the distance of its contour "
         "points to that fit (mm).</p>\n<table id=\"cross-validation\">\n<tr><th>slice left out</th>"
         "<th>fit: mean / p95 / max</th><th>TPS</th><th>exact fit</th></tr>\n";
    auto cell = [&](const nlohmann::json& m) {
      return m.contains("mean") ? number(m["mean"], 3) + " / " + number(m["p95"], 2) + " / " + number(m["max"], 2)
                                : escape(m.value("refused", std::string("none")));
    };
    for (const auto& r : s["cross_validation"]["slices"])
      h << "<tr><td>" << escape(r["slice"].get<std::string>()) << "</td><td>" << cell(r["fit"]) << "</td><td>"
        << cell(r["tps"]) << "</td><td>" << cell(r["exact"]) << "</td></tr>\n";
    const auto& o = s["cross_validation"]["overall"];
    h << "<tr><th>all</th><th>" << cell(o["fit"]) << "</th><th>" << cell(o["tps"]) << "</th><th>" << cell(o["exact"])
      << "</th></tr>\n</table>\n";
  }
  h << "<h2>Stage times</h2>\n<table id=\"stage-times\">\n<tr><th>stage</th><th>seconds</th></tr>\n";
  for (const auto& [stage, t] : s["seconds"].items())
    h << "<tr><td>" << escape(stage) << "</td><td>" << number(t, 3) << "</td></tr>\n";
  h << "</table>\n<h2>Fitted surface</h2>\n";
  for (const auto& im : c.views)
    h << figure(im);
  if (c.views.empty())
    h << "<p>" << escape(c.viewsNote) << "</p>\n";
  h << "<h2>Triangle quality</h2>\n";
  for (const auto& im : c.histogram)
    h << figure(im);
  if (!c.slices.empty()) {
    h << "<h2>Slices, contours and markers</h2>\n";
    for (const auto& im : c.slices)
      h << figure(im);
  }
  // For checking in a browser: how many pictures decoded (the test reads it back).
  h << "<script>window.addEventListener('load',function(){var im=document.images,n=0;"
       "for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0)n++;}"
       "document.body.setAttribute('data-images',n+'/'+im.length);});</script>\n</body>\n</html>\n";
  writeFileAtomically(html, h.str());
}

} // namespace tagmesh::app
