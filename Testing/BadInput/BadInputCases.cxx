#include "BadInputCases.h"

#include "tagmesh/deformation/BoxTetMesh.h"
#include "tagmesh/deformation/FemExport.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/test/TestSupport.h"

#include <vtkCellType.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace tagmesh::badinput {
namespace {

void write(const fs::path& p, const std::string& text)
{
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

std::string read(const fs::path& p)
{
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void randomBytes(const fs::path& p, std::size_t n = 4096, unsigned seed = 7)
{
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (char& c : s)
    c = static_cast<char>(rng() & 0xff);
  write(p, s);
}

void truncated(const fs::path& from, const fs::path& to, double fraction = 0.6)
{
  const std::string s = read(from);
  write(to, s.substr(0, static_cast<std::size_t>(s.size() * fraction)));
}

void run(const std::string& args)
{
  const auto r = test::runTagmesh(args);
  if (r.exitCode != 0)
    throw std::runtime_error("bad-input fixture: tagmesh " + args + " failed: " + r.err);
}

// Legacy VTK ASCII polydata with arbitrary polygons (sizes as given).
void legacyVtk(const fs::path& p, const std::vector<std::array<double, 3>>& V, const std::vector<std::vector<int>>& cells,
               const std::string& kind = "POLYGONS")
{
  std::ostringstream s;
  s << "# vtk DataFile Version 3.0\nbad input case\nASCII\nDATASET POLYDATA\nPOINTS " << V.size() << " double\n";
  for (const auto& v : V)
    s << v[0] << " " << v[1] << " " << v[2] << "\n";
  if (!cells.empty()) {
    std::size_t n = 0;
    for (const auto& c : cells)
      n += c.size() + 1;
    s << kind << " " << cells.size() << " " << n << "\n";
    for (const auto& c : cells) {
      s << c.size();
      for (int i : c)
        s << " " << i;
      s << "\n";
    }
  }
  write(p, s.str());
}

// A closed, outward tetrahedron surface (the valid base of the mesh cases).
const std::vector<std::array<double, 3>> kTetV = {{0, 0, 0}, {30, 0, 0}, {0, 30, 0}, {0, 0, 30}};
const std::vector<std::vector<int>> kTetF = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

// Rewrites a CSV: `edit(fields, row)` on every data row (row 0 = first after the header);
// return false to drop the row.
void editCsv(const fs::path& in, const fs::path& out,
             const std::function<bool(std::vector<std::string>&, int)>& edit, const std::string& header = "")
{
  std::ifstream f(in);
  std::string line, text;
  std::getline(f, line);
  text = (header.empty() ? line : header) + "\n";
  int row = 0;
  while (std::getline(f, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ','))
      c.push_back(x);
    if (edit(c, row++)) {
      for (std::size_t k = 0; k < c.size(); ++k)
        text += (k ? "," : "") + c[k];
      text += "\n";
    }
  }
  write(out, text);
}

void copyDicom(const fs::path& fx, const fs::path& dir) { fs::copy(fx / "study/dicom", dir / "dicom", fs::copy_options::recursive); }

void dcmodify(const std::string& args, const fs::path& file)
{
  const std::string cmd = "dcmodify -nb -q " + args + " " + file.string() + " >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error("bad-input fixture: " + cmd + " failed");
}

std::vector<Case> makeCases()
{
  std::vector<Case> c;
  auto add = [&](std::string name, std::string args, std::string fragment, decltype(Case::setup) setup = {}) {
    c.push_back({std::move(name), std::move(args), std::move(fragment), std::move(setup), false});
  };

  // ---- files, through the mesh front door (tagmesh quality) in every format ----
  for (const std::string ext : {"vtp", "vtk", "stl", "obj", "ply"}) {
    const std::string f = "{case}/m." + ext;
    add("mesh_" + ext + "_missing", "quality {case}/missing." + ext, "missing." + ext);
    add("mesh_" + ext + "_empty", "quality " + f, "m." + ext, [ext](auto d, auto) { write(d / ("m." + ext), ""); });
    add("mesh_" + ext + "_random_bytes", "quality " + f, "m." + ext,
        [ext](auto d, auto) { randomBytes(d / ("m." + ext)); });
    add("mesh_" + ext + "_truncated", "quality " + f, "m." + ext,
        [ext](auto d, auto fx) { truncated(fx / ("model." + ext), d / ("m." + ext)); });
    add("mesh_" + ext + "_wrong_format", "quality " + f, "m." + ext,
        [ext](auto d, auto) { write(d / ("m." + ext), "slice,frame,label\nSA01,0,endo\n"); });
    add("mesh_" + ext + "_directory", "quality " + f, "m." + ext,
        [ext](auto d, auto) { fs::create_directories(d / ("m." + ext)); });
  }
  add("mesh_unknown_extension", "quality {case}/m.xyz", "unknown mesh extension",
      [](auto d, auto fx) { fs::copy(fx / "model.vtp", d / "m.xyz"); });
  c.push_back({"mesh_unreadable", "quality {case}/m.vtp", "permission denied",
               [](auto d, auto fx) {
                 fs::copy(fx / "model.vtp", d / "m.vtp");
                 fs::permissions(d / "m.vtp", fs::perms::none);
               },
               true});

  // ---- mesh content, through the model door of `landmarks` (a closed LV surface) ----
  const std::string lm = "landmarks --contours {fx}/seg/contours.csv --model {case}/m.vtk -o {out}";
  add("mesh_points_only", lm, "m.vtk", [](auto d, auto) { legacyVtk(d / "m.vtk", kTetV, {}); });
  add("mesh_lines_only", lm, "m.vtk", [](auto d, auto) { legacyVtk(d / "m.vtk", kTetV, {{0, 1}, {1, 2}}, "LINES"); });
  add("mesh_quads", lm, "expected triangles only", [](auto d, auto) {
    legacyVtk(d / "m.vtk", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2, 3}});
  });
  add("mesh_nan_text", lm, "m.vtk", [](auto d, auto) { // "nan" in a text file: a parse error
    auto V = kTetV;
    V[2][1] = std::nan("");
    legacyVtk(d / "m.vtk", V, kTetF);
  });
  auto binaryMesh = [](double bad) {
    return [bad](const fs::path& d, const fs::path&) {
      TriangleMesh m;
      m.V.resize(4, 3);
      for (int i = 0; i < 4; ++i)
        m.V.row(i) << kTetV[i][0], kTetV[i][1], kTetV[i][2];
      m.F.resize(4, 3);
      for (int f = 0; f < 4; ++f)
        m.F.row(f) << kTetF[f][0], kTetF[f][1], kTetF[f][2];
      m.V(2, 1) = bad;
      auto w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
      w->SetInputData(toPolyData(m));
      w->SetFileName((d / "m.vtp").c_str());
      w->Write();
    };
  };
  const std::string lmVtp = "landmarks --contours {fx}/seg/contours.csv --model {case}/m.vtp -o {out}";
  add("mesh_nan_coordinate", lmVtp, "non-finite", binaryMesh(std::nan("")));
  add("mesh_inf_coordinate", lmVtp, "non-finite", binaryMesh(std::numeric_limits<double>::infinity()));
  add("mesh_duplicate_vertices", lm, "duplicate vertices", [](auto d, auto) {
    auto V = kTetV;
    V.push_back(V[0]); // vertex 4 = vertex 0: the surface is cut open there
    legacyVtk(d / "m.vtk", V, {{0, 2, 1}, {4, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  });
  add("mesh_degenerate_triangle", lm, "zero area", [](auto d, auto) {
    auto V = kTetV;
    V.push_back({15, 0, 0}); // on the edge 0-1: the split leaves a flat triangle
    legacyVtk(d / "m.vtk", V, {{0, 2, 1}, {0, 4, 3}, {4, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 1, 4}});
  });
  add("mesh_hole", lm, "boundary edges", [](auto d, auto) {
    legacyVtk(d / "m.vtk", kTetV, {kTetF[0], kTetF[1], kTetF[2]});
  });
  add("mesh_non_manifold_edge", lm, "non-manifold", [](auto d, auto) {
    auto V = kTetV;
    V.push_back({20, 20, -20});
    auto F = kTetF;
    F.push_back({0, 1, 4}); // a fin on edge 0-1: three triangles there
    legacyVtk(d / "m.vtk", V, F);
  });
  add("mesh_two_components", lm, "components", [](auto d, auto) {
    auto V = kTetV;
    auto F = kTetF;
    for (const auto& v : kTetV)
      V.push_back({v[0] + 100, v[1], v[2]});
    for (const auto& f : kTetF)
      F.push_back({f[0] + 4, f[1] + 4, f[2] + 4});
    legacyVtk(d / "m.vtk", V, F);
  });
  add("mesh_inverted", lm, "inwards", [](auto d, auto) {
    auto F = kTetF;
    for (auto& f : F)
      std::swap(f[1], f[2]);
    legacyVtk(d / "m.vtk", kTetV, F);
  });
  add("mesh_inconsistent_orientation", lm, "orientation", [](auto d, auto) {
    auto F = kTetF;
    std::swap(F[3][1], F[3][2]);
    legacyVtk(d / "m.vtk", kTetV, F);
  });
  add("mesh_index_out_of_range", lm, "m.vtk", [](auto d, auto) { legacyVtk(d / "m.vtk", kTetV, {{0, 1, 7}}); });
  // A PLY face list of float type holding an index beyond any integer (found by the fuzzer:
  // the conversion was undefined).
  add("mesh_ply_float_index", "landmarks --contours {fx}/seg/contours.csv --model {case}/m.ply -o {out}",
      "is not a whole number", [](auto d, auto) {
        write(d / "m.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 4\nproperty list uchar float vertex_indices\nend_header\n"
                           "0 0 0\n30 0 0\n0 30 0\n0 0 30\n3 0 2 1\n3 0 1 5.5e49\n3 0 3 2\n3 1 2 3\n");
      });
  // More words on a section's line than its counts (found by the fuzzer: VTK 9.1 reads them as
  // cell data and crashes).
  add("mesh_words_after_counts", lm, "malformed POLYGONS line", [](auto d, auto) {
    write(d / "m.vtk", "# vtk DataFile Version 3.0\ntet\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n0 0 0\n30 0 0\n"
                       "0 30 0\n0 0 30\nPOLYGONS 4 16 vtk DataFile Version\n3 0 2 1\n3 0 3\n3\n3 0 3 2\n3 1 2 3\n");
  });

  // ---- contour tables (landmarks --contours) ----
  const std::string ct = "landmarks --contours {case}/c.csv --model {fx}/model.vtp -o {out}";
  auto contours = [](std::function<bool(std::vector<std::string>&, int)> e, std::string header = "") {
    return [e, header](const fs::path& d, const fs::path& fx) { editCsv(fx / "seg/contours.csv", d / "c.csv", e, header); };
  };
  add("contours_missing", "landmarks --contours {case}/none.csv --model {fx}/model.vtp -o {out}", "none.csv");
  add("contours_empty", ct, "c.csv", [](auto d, auto) { write(d / "c.csv", ""); });
  add("contours_header_only", ct, "c.csv", [](auto d, auto) { write(d / "c.csv", "slice,frame,label,index,x,y,z,u,v\n"); });
  add("contours_missing_column", ct, "'z'", contours([](auto& r, int) { r.erase(r.begin() + 6); return true; },
                                                     "slice,frame,label,index,x,y,u,v"));
  add("contours_not_a_number", ct, "c.csv", contours([](auto& r, int i) { if (i == 5) r[4] = "abc"; return true; }));
  add("contours_nan", ct, "c.csv", contours([](auto& r, int i) { if (i == 5) r[4] = "nan"; return true; }));
  add("contours_too_few_points", ct, "at least 3 points", contours([](auto& r, int) {
        return !(r[0] == "SA02" && r[1] == "0" && r[2] == "endo" && std::stoi(r[3]) > 1);
      }));
  add("contours_unknown_label", ct, "label", contours([](auto& r, int i) { if (i == 3) r[2] = "middle"; return true; }));
  add("contours_negative_frame", ct, "frame", contours([](auto& r, int i) { if (i == 3) r[1] = "-1"; return true; }));
  add("contours_frame_absent", "landmarks --contours {fx}/seg/contours.csv --model {fx}/model.vtp --frame 9 -o {out}",
      "frame 9");
  add("contours_point_off_plane", ct, "plane", contours([](auto& r, int i) {
        if (i == 10)
          r[6] = std::to_string(std::stod(r[6]) + 25.0);
        return true;
      }));
  add("contours_coincident_points", ct, "SA02", contours([](auto& r, int) {
        if (r[0] == "SA02" && r[2] == "endo") {
          r[4] = "10";
          r[5] = "10";
          r[6] = "10";
        }
        return true;
      }));
  add("contours_directory", ct, "c.csv", [](auto d, auto) { fs::create_directories(d / "c.csv"); });
  add("contours_random_bytes", ct, "c.csv", [](auto d, auto) { randomBytes(d / "c.csv"); });
  add("contours_weight_negative", ct, "'weight'", contours([](auto& r, int i) {
        r.push_back(i == 7 ? "-2" : "1");
        return true;
      }, "slice,frame,label,index,x,y,z,u,v,weight"));
  add("contours_no_short_axis", ct, "LA01", contours([](auto& r, int) { return r[0].rfind("LA", 0) == 0; }));

  // ---- landmark tables (deform --landmarks) ----
  const std::string dl = "deform --model {fx}/model.vtp --landmarks {case}/l.csv -o {out}";
  auto landmarks = [](std::function<bool(std::vector<std::string>&, int)> e, std::string header = "") {
    return [e, header](const fs::path& d, const fs::path& fx) { editCsv(fx / "lm/landmarks.csv", d / "l.csv", e, header); };
  };
  add("landmarks_missing", "deform --model {fx}/model.vtp --landmarks {case}/none.csv -o {out}", "none.csv");
  add("landmarks_empty", dl, "l.csv", [](auto d, auto) { write(d / "l.csv", ""); });
  add("landmarks_header_only", dl, "l.csv", landmarks([](auto&, int) { return false; }));
  add("landmarks_missing_column", dl, "'image_z'", landmarks([](auto& r, int) { r.erase(r.begin() + 8); return true; },
      "id,label,slice,model_x,model_y,model_z,image_x,image_y,triangle,bary_u,bary_v,index,weight"));
  add("landmarks_not_a_number", dl, "l.csv", landmarks([](auto& r, int i) { if (i == 2) r[6] = "x1"; return true; }));
  add("landmarks_nan", dl, "l.csv", landmarks([](auto& r, int i) { if (i == 2) r[7] = "nan"; return true; }));
  add("landmarks_weight_zero", dl, "'weight'", landmarks([](auto& r, int i) { if (i == 3) r[13] = "0"; return true; }));
  add("landmarks_too_few", dl, "landmark pairs", landmarks([](auto&, int i) { return i < 2; }));
  add("landmarks_triangle_out_of_range", dl, "triangle", landmarks([](auto& r, int i) { if (i == 4) r[9] = "999999"; return true; }));
  add("landmarks_negative_triangle", dl, "triangle", landmarks([](auto& r, int i) { if (i == 4) r[9] = "-5"; return true; }));
  add("landmarks_barycentric_out_of_range", dl, "barycentric", landmarks([](auto& r, int i) {
        if (i == 4)
          r[10] = "2.5";
        return true;
      }));
  add("landmarks_collinear", dl, "collinear", landmarks([](auto& r, int i) {
        r[6] = std::to_string(i);
        r[7] = std::to_string(2.0 * i);
        r[8] = std::to_string(-1.0 * i);
        return true;
      }));
  add("landmarks_coincident", dl, "coincide", landmarks([](auto& r, int) {
        r[6] = "5";
        r[7] = "5";
        r[8] = "5";
        return true;
      }));
  add("landmarks_duplicate_id", dl, "id", landmarks([](auto& r, int i) { if (i == 3) r[0] = "1"; return true; }));
  add("landmarks_far_from_model", dl, "mm from the model surface", landmarks([](auto& r, int i) {
        if (i == 6)
          r[3] = std::to_string(std::stod(r[3]) + 30);
        return true;
      }));

  // ---- contour mappings (landmarks --mapping) ----
  const std::string mp = "landmarks --contours {fx}/seg/contours.csv --model {fx}/model.vtp --mapping {case}/m.json -o {out}";
  add("mapping_missing", "landmarks --contours {fx}/seg/contours.csv --model {fx}/model.vtp --mapping {case}/none.json -o {out}",
      "none.json");
  add("mapping_invalid_json", mp, "m.json", [](auto d, auto) { write(d / "m.json", "{\"columns\": {\"x\": "); });
  add("mapping_not_an_object", mp, "m.json", [](auto d, auto) { write(d / "m.json", "[1, 2, 3]"); });
  add("mapping_unknown_key", mp, "colums", [](auto d, auto) { write(d / "m.json", "{\"colums\": {}}"); });
  add("mapping_absent_column", mp, "X_mm", [](auto d, auto) { write(d / "m.json", "{\"columns\": {\"x\": \"X_mm\"}}"); });
  add("mapping_unknown_role", mp, "XA", [](auto d, auto) { write(d / "m.json", "{\"roles\": {\"SA01\": \"XA\"}}"); });

  // ---- studies (segment) ----
  add("study_missing", "segment {case}/none -o {out}", "none");
  add("study_empty_folder", "segment {case}/s -o {out}", "s", [](auto d, auto) { fs::create_directories(d / "s"); });
  add("study_random_file", "segment {case}/s.json -o {out}", "s.json", [](auto d, auto) { randomBytes(d / "s.json"); });
  auto manifest = [](std::function<void(std::string&)> e) {
    return [e](const fs::path& d, const fs::path& fx) {
      fs::copy(fx / "study", d / "s", fs::copy_options::recursive);
      std::string m = read(d / "s/study.json");
      e(m);
      write(d / "s/study.json", m);
    };
  };
  auto replace = [](std::string& s, const std::string& a, const std::string& b) {
    const auto i = s.find(a);
    if (i == std::string::npos)
      throw std::runtime_error("bad-input fixture: '" + a + "' not in study.json");
    s.replace(i, a.size(), b);
  };
  add("study_manifest_invalid_json", "segment {case}/s -o {out}", "study.json",
      manifest([](std::string& m) { m = m.substr(0, m.size() / 2); }));
  add("study_manifest_no_slices", "segment {case}/s -o {out}", "slices",
      manifest([replace](std::string& m) { replace(m, "\"slices\"", "\"slice_list\""); }));
  add("study_manifest_wrong_format", "segment {case}/s -o {out}", "format",
      manifest([replace](std::string& m) { replace(m, "\"tagmesh-study\"", "\"other-study\""); }));
  add("study_manifest_image_missing", "segment {case}/s -o {out}", "SA02.nii.gz",
      [](auto d, auto fx) {
        fs::copy(fx / "study", d / "s", fs::copy_options::recursive);
        fs::remove(d / "s/nifti/SA02.nii.gz");
      });
  add("study_nifti_random_bytes", "segment {case}/s -o {out}", "SA02.nii.gz", [](auto d, auto fx) {
    fs::copy(fx / "study", d / "s", fs::copy_options::recursive);
    randomBytes(d / "s/nifti/SA02.nii.gz");
  });
  add("study_nifti_truncated", "segment {case}/s -o {out}", "SA02.nii.gz", [](auto d, auto fx) {
    fs::copy(fx / "study", d / "s", fs::copy_options::recursive);
    truncated(fx / "study/nifti/SA02.nii.gz", d / "s/nifti/SA02.nii.gz", 0.5);
  });
  add("study_nifti_wrong_frames", "segment {case}/s -o {out}", "frames",
      manifest([replace](std::string& m) { replace(m, "\"frames\": 3", "\"frames\": 5"); }));
  // Slice names become output file names (slices/<name>_fNN.png): a path would write elsewhere.
  add("study_manifest_name_path", "segment {case}/s -o {out}", "name \"../../escaped\" is not a plain file name",
      manifest([replace](std::string& m) { replace(m, "\"name\": \"SA01\"", "\"name\": \"../../escaped\""); }));
  // Image paths of study.json stay inside its folder (it would read any file of the machine).
  add("study_manifest_path_outside", "segment {case}/s -o {out}",
      "slices[1]: field \"file\" is \"../../../../etc/passwd\", which leads outside the folder of study.json",
      manifest([replace](std::string& m) { replace(m, "\"nifti/SA02.nii.gz\"", "\"../../../../etc/passwd\""); }));
  add("study_manifest_dicom_outside", "segment {case}/s -o {out}", "slices[0]: field \"dicom\" is \"dicom/../../../etc\"",
      manifest([replace](std::string& m) { replace(m, "\"dicom/SA01\"", "\"dicom/../../../etc\""); }));
  add("study_manifest_absolute_path", "segment {case}/s -o {out}", "field \"file\" is the absolute path \"/etc/passwd\"",
      manifest([replace](std::string& m) { replace(m, "\"nifti/SA01.nii.gz\"", "\"/etc/passwd\""); }));
  add("study_folder_without_images", "segment {case}/s -o {out}", "s", [](auto d, auto) {
    write(d / "s/readme.txt", "notes\n");
    write(d / "s/table.csv", "a,b\n1,2\n");
  });

  // ---- DICOM (segment DICOMDIR) ----
  const std::string dc = "segment {case}/dicom -o {out}";
  auto dicom = [](std::function<void(const fs::path&)> e) {
    return [e](const fs::path& d, const fs::path& fx) {
      copyDicom(fx, d);
      e(d / "dicom");
    };
  };
  add("dicom_no_pixel_data", dc, "IM_0002.dcm", dicom([](auto d) { dcmodify("-ea \"(7fe0,0010)\"", d / "SA01/IM_0002.dcm"); }));
  add("dicom_no_orientation", dc, "ImageOrientationPatient",
      dicom([](auto d) { dcmodify("-ea \"(0020,0037)\"", d / "SA02/IM_0001.dcm"); }));
  add("dicom_no_pixel_spacing", dc, "PixelSpacing", dicom([](auto d) { dcmodify("-ea \"(0028,0030)\"", d / "SA02/IM_0001.dcm"); }));
  add("dicom_zero_spacing", dc, "PixelSpacing", dicom([](auto d) { dcmodify("-m \"(0028,0030)=0\\\\0\"", d / "SA01/IM_0001.dcm"); }));
  add("dicom_nan_spacing", dc, "PixelSpacing", dicom([](auto d) { dcmodify("-m \"(0028,0030)=nan\\\\nan\"", d / "SA01/IM_0001.dcm"); }));
  add("dicom_inconsistent_size", dc, "IM_0002.dcm", [](auto d, auto fx) {
    copyDicom(fx, d);
    const fs::path other = fx / "other/dicom/SA01/IM_0002.dcm"; // 64 x 64 where the series is 96 x 96
    fs::copy(other, d / "dicom/SA01/IM_0002.dcm", fs::copy_options::overwrite_existing);
    const std::string uid = [&] {
      FILE* p = popen(("dcmdump -q +P 0020,000e " + (d / "dicom/SA01/IM_0001.dcm").string()).c_str(), "r");
      char buf[512] = {0};
      const std::string line = fgets(buf, sizeof buf, p) ? buf : "";
      pclose(p);
      const auto a = line.find('['), b = line.find(']');
      return line.substr(a + 1, b - a - 1);
    }();
    dcmodify("-m \"(0020,000e)=" + uid + "\"", d / "dicom/SA01/IM_0002.dcm");
  });
  add("dicom_single_image_series", dc, "cine", dicom([](auto d) {
        for (const auto& s : fs::directory_iterator(d))
          for (const char* f : {"IM_0002.dcm", "IM_0003.dcm"})
            fs::remove(s.path() / f);
      }));
  add("dicom_random_bytes", dc, "IM_0002.dcm", dicom([](auto d) { randomBytes(d / "SA01/IM_0002.dcm"); }));
  add("dicom_truncated", dc, "IM_0002.dcm", dicom([](auto d) {
        const std::string s = read(d / "SA01/IM_0002.dcm");
        write(d / "SA01/IM_0002.dcm", s.substr(0, s.size() / 2));
      }));
  // Hostile headers, refused before ITK reads the file (it aborts on a size the pixel data
  // cannot hold, and prints lines of its own for a bit depth it cannot read).
  const auto header = [dicom](std::string edits) {
    return dicom([edits](auto d) { dcmodify(edits, d / "SA01/IM_0001.dcm"); });
  };
  add("dicom_huge_rows_columns", dc, "SA01/IM_0001.dcm: Rows (0028,0010) is 60000, expected 1 to 4096",
      header("-m \"(0028,0010)=60000\" -m \"(0028,0011)=60000\""));
  add("dicom_pixel_data_short", dc, "SA01/IM_0001.dcm: pixel data (7FE0,0010) holds 18432 bytes",
      header("-m \"(0028,0010)=1000\" -m \"(0028,0011)=1000\""));
  add("dicom_zero_orientation", dc, "SA01/IM_0001.dcm: ImageOrientationPatient (0020,0037) '0\\0\\0\\0\\0\\0'",
      header("-m \"(0020,0037)=0\\\\0\\\\0\\\\0\\\\0\\\\0\""));
  add("dicom_skewed_orientation", dc, "SA01/IM_0001.dcm: ImageOrientationPatient (0020,0037)",
      header("-m \"(0020,0037)=1\\\\0\\\\0\\\\0.5\\\\0.5\\\\0\""));
  add("dicom_bits_allocated_7", dc, "SA01/IM_0001.dcm: BitsAllocated (0028,0100) is 7, expected 8 or 16",
      header("-m \"(0028,0100)=7\""));
  add("dicom_bits_stored_above_allocated", dc, "SA01/IM_0001.dcm: BitsStored (0028,0101) is 17",
      header("-m \"(0028,0101)=17\""));
  add("dicom_three_samples_per_pixel", dc, "SA01/IM_0001.dcm: SamplesPerPixel (0028,0002) is 3",
      header("-m \"(0028,0002)=3\""));
  // Every file of a series one image: the same InstanceNumber and TriggerTime (taken as frames
  // of the cycle before).
  add("dicom_duplicate_frames", dc, "SA01/IM_0002.dcm: the same TriggerTime (0018,1060) 0 and InstanceNumber (0020,0013) 1",
      dicom([](auto d) {
        for (const auto& f : fs::directory_iterator(d / "SA01"))
          dcmodify("-m \"(0020,0013)=1\" -m \"(0018,1060)=0\"", f.path());
      }));

  // ---- tetrahedral meshes and regions (deform-volume) ----
  const std::string dv = "deform-volume --mesh {case}/t.vtu --handle 4 4 4 7 7 7 --move 0 0 1 -o {out}";
  const std::string dvOk = "deform-volume --mesh {fx}/box.vtu";
  add("tets_missing", "deform-volume --mesh {case}/none.vtu --handle 0 0 0 1 1 1 --move 0 0 1 -o {out}", "none.vtu");
  add("tets_empty", dv, "t.vtu", [](auto d, auto) { write(d / "t.vtu", ""); });
  add("tets_random_bytes", dv, "t.vtu", [](auto d, auto) { randomBytes(d / "t.vtu"); });
  add("tets_truncated", dv, "t.vtu", [](auto d, auto fx) { truncated(fx / "box.vtu", d / "t.vtu"); });
  add("tets_triangles_only", dv, "not a tetrahedron", [](auto d, auto) {
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    auto pts = vtkSmartPointer<vtkPoints>::New();
    for (const auto& v : kTetV)
      pts->InsertNextPoint(v.data());
    grid->SetPoints(pts);
    for (const auto& f : kTetF) {
      const vtkIdType ids[3] = {f[0], f[1], f[2]};
      grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
    }
    auto w = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    w->SetInputData(grid);
    w->SetFileName((d / "t.vtu").c_str());
    w->Write();
  });
  add("region_wrong_count", dvOk + " --handle 1 2 3 4 5 --move 0 0 1 -o {out}", "--handle");
  add("region_negative_radius", dvOk + " --handle 5 5 5 -1 --move 0 0 1 -o {out}", "radius");
  add("region_inverted_box", dvOk + " --handle 9 9 9 1 1 1 --move 0 0 1 -o {out}", "maximum corner");
  add("region_selects_nothing", dvOk + " --handle 100 100 100 101 101 101 --move 0 0 1 -o {out}", "selects no vertex");
  add("region_fixed_wrong_count", dvOk + " --handle 4 4 4 7 7 7 --fixed 1 2 --move 0 0 1 -o {out}", "--fixed");
  add("option_order_unknown", dvOk + " --handle 4 4 4 7 7 7 --move 0 0 1 --order triple -o {out}", "--order");
  add("option_cells_unknown", dvOk + " --handle 4 4 4 7 7 7 --move 0 0 1 --cells hexagonal -o {out}", "--cells");
  add("option_move_two_numbers", dvOk + " --handle 4 4 4 7 7 7 --move 0 1 -o {out}", "--move");
  add("option_handle_nan", dvOk + " --handle nan 4 4 7 7 7 --move 0 0 1 -o {out}", "--handle");
  add("option_cell_size_zero", "deform-volume --mesh {fx}/model.vtp --handle 0 0 -10 5 --move 0 0 1 --cell-size 0 -o {out}",
      "--cell-size");

  // ---- texture deformation (sculpt) ----
  const std::string sc = "sculpt --mesh {fx}/model.vtp --camera-position 0 -250 -47 --focal-point 0 0 -47 --view-up 0 0 1";
  const std::string square = " --polygon 250 250 350 250 350 350 250 350";
  add("sculpt_no_region", sc + " --move 0 0 1 -o {out}", "--polygon or --mask");
  add("sculpt_no_displacement", sc + square + " -o {out}", "--move or --along-normal");
  add("sculpt_odd_polygon", sc + " --polygon 1 2 3 4 5 --move 0 0 1 -o {out}", "--polygon");
  add("sculpt_even_kernel", sc + square + " --move 0 0 1 --kernel 12 -o {out}", "--kernel");
  add("sculpt_unknown_blur", sc + square + " --move 0 0 1 --blur box -o {out}", "--blur");
  add("sculpt_camera_coincident", "sculpt --mesh {fx}/model.vtp --camera-position 0 0 0 --focal-point 0 0 0" + square +
      " --move 0 0 1 -o {out}", "coincide");
  add("sculpt_view_up_along_view", "sculpt --mesh {fx}/model.vtp --camera-position 0 -250 -47 --focal-point 0 0 -47 --view-up 0 1 0" + square + " --move 0 0 1 -o {out}", "view up");
  add("sculpt_region_off_mesh", sc + " --polygon 0 0 20 0 20 20 --move 0 0 1 -o {out}", "covers no vertex");
  add("sculpt_mask_missing", sc + " --mask {case}/none.png --move 0 0 1 -o {out}", "none.png");
  add("sculpt_mask_not_an_image", sc + " --mask {case}/m.png --move 0 0 1 -o {out}", "m.png",
      [](auto d, auto) { randomBytes(d / "m.png"); });
  add("sculpt_view_angle_out_of_range", sc + square + " --move 0 0 1 --view-angle 190 -o {out}", "--view-angle");
  add("sculpt_move_nan", sc + square + " --move 0 nan 1 -o {out}", "--move");

  // ---- options of the other subcommands ----
  add("phantom_negative_snr", "phantom -o {out} --snr -1", "--snr");
  add("phantom_zero_tag_spacing", "phantom -o {out} --tag-spacing 0", "--tag-spacing");
  add("phantom_tag_angle_out_of_range", "phantom -o {out} --tag-angle 400", "--tag-angle");
  add("phantom_zero_frames", "phantom -o {out} --frames 0", "--frames");
  add("phantom_zero_matrix", "phantom -o {out} --matrix 0", "--matrix");
  add("phantom_negative_slices", "phantom -o {out} --sa-slices -1", "--sa-slices");
  add("phantom_too_few_rows", "phantom -o {out} --matrix 64 5", "--matrix");
  add("phantom_three_matrix_sizes", "phantom -o {out} --matrix 64 64 64", "--matrix");
  add("phantom_negative_misregistration", "phantom -o {out} --misregistration -1", "--misregistration");
  add("phantom_coil_bias_over_one", "phantom -o {out} --coil-bias 1.5", "--coil-bias");
  add("phantom_negative_fat", "phantom -o {out} --epicardial-fat -2", "--epicardial-fat");
  add("phantom_unknown_contrast", "phantom -o {out} --contrast sepia", "--contrast");
  add("phantom_negative_washout", "phantom -o {out} --blood-washout-frames -1", "--blood-washout-frames");
  add("phantom_base_descent_too_far", "phantom -o {out} --base-descent 40", "--base-descent");
  add("phantom_unknown_realism", "phantom -o {out} --realism extreme", "--realism");
  add("generic_model_zero_vertices", "generic-model -o {out}/m.vtp --vertices 0", "--vertices");
  add("fit_zero_cell_size", "fit --contours {fx}/seg/contours.csv -o {out} --cell-size 0", "--cell-size");
  add("fit_zero_facet_distance", "fit --contours {fx}/seg/contours.csv -o {out} --facet-distance 0", "--facet-distance");
  add("fit_negative_frame", "fit {fx}/study -o {out} --frame -1", "--frame");
  add("fit_frame_beyond_study", "fit {fx}/study -o {out} --frame 99", "frame 99");
  add("fit_two_sa_points", "fit --contours {fx}/seg/contours.csv -o {out} --sa-points 2", "--sa-points");
  add("fit_model_missing", "fit --contours {fx}/seg/contours.csv --model {case}/none.vtp -o {out}", "none.vtp");
  add("fit_no_input", "fit -o {out}", "study");
  add("fit_two_slices", "fit --contours {case}/c.csv -o {out} --no-fem", "at least 3",
      contours([](auto& r, int) { return r[0] == "SA01" || r[0] == "SA02"; }));
  add("segment_seed_wrong_count", "segment {fx}/study -o {out} --seed 1 2", "--seed");
  add("segment_seed_off_the_images", "segment {fx}/study -o {out} --seed 9999 9999 9999", "seed");
  add("segment_init_contours_missing", "segment {fx}/study -o {out} --init-contours {case}/none.csv", "none.csv");
  const std::string pts = "segment {fx}/study -o {out} --points {case}/p.csv";
  add("segment_points_missing", "segment {fx}/study -o {out} --points {case}/none.csv", "none.csv");
  add("segment_points_unknown_slice", pts, "no short-axis slice named 'SA99'",
      [](auto d, auto) { write(d / "p.csv", "slice,x,y,z\nSA99,0,0,0\n"); });
  add("segment_points_slice_twice", pts, "one point per slice",
      [](auto d, auto) { write(d / "p.csv", "slice,x,y,z\nSA01,0,0,0\nSA01,1,1,1\n"); });
  add("segment_points_no_z", pts, "'z'", [](auto d, auto) { write(d / "p.csv", "slice,x,y\nSA01,0,0\n"); });
  add("segment_points_off_the_plane", pts, "off its plane",
      [](auto d, auto) { write(d / "p.csv", "slice,x,y,z\nSA01,9999,9999,9999\n"); });
  add("landmarks_zero_sa_points", "landmarks --contours {fx}/seg/contours.csv --model {fx}/model.vtp --sa-points 0 -o {out}",
      "--sa-points");
  add("deform_unknown_method", "deform --model {fx}/model.vtp --landmarks {fx}/lm/landmarks.csv --method rbf -o {out}", "--method");
  add("deform_zero_stride", "deform --model {fx}/model.vtp --landmarks {fx}/lm/landmarks.csv --lso-stride 0 -o {out}",
      "--lso-stride");
  add("deform_feature_angle_out_of_range",
      "deform --model {fx}/model.vtp --landmarks {fx}/lm/landmarks.csv --feature-angle 200 -o {out}", "--feature-angle");
  add("deform_zero_weight", "deform --model {fx}/model.vtp --landmarks {fx}/lm/landmarks.csv --landmark-weight 0 -o {out}",
      "--landmark-weight");
  add("slab_negative_lift", "slab-comparison -o {out} --lift -1", "--lift");
  add("slab_handle_too_wide", "slab-comparison -o {out} --handle 100", "--handle");
  add("compare_reference_missing", "compare {fx}/seg {case}/none", "none");
  add("compare_zero_radius", "compare {fx}/seg {fx}/study/truth --radius 0", "--radius");
  add("build_model_contours_missing", "build-model --contours {case}/none.csv -o {out}/m.vtp", "none.csv");
  add("build_model_zero_voxel", "build-model --contours {fx}/study/truth/contours.csv -o {out}/m.vtp --voxel 0", "--voxel");
  add("quality_mesh_missing", "quality {case}/none.vtp", "none.vtp");
  add("demo_data_missing", "demo -o {out} --data {case}/none", "none");
  add("unknown_subcommand", "reticulate -o {out}", "reticulate");
  add("unknown_option", "segment {fx}/study -o {out} --colour blue", "--colour");

  // ---- an output that would overwrite an input ----
  add("output_is_the_study", "segment {case}/s -o {case}/s", "is the input", [](auto d, auto fx) {
    fs::copy(fx / "study", d / "s", fs::copy_options::recursive);
  });
  add("output_is_the_contours", "build-model --contours {case}/c.csv -o {case}/c.csv", "is the input",
      [](auto d, auto fx) { fs::copy(fx / "study/truth/contours.csv", d / "c.csv"); });
  add("output_is_the_mesh", sc.substr(0, 0) + "sculpt --mesh {case}/m.vtp --camera-position 0 -250 -47 --focal-point 0 0 -47 "
      "--view-up 0 0 1" + square + " --move 0 0 1 -o {case}/m.vtp", "is the input",
      [](auto d, auto fx) { fs::copy(fx / "model.vtp", d / "m.vtp"); });
  add("output_is_the_contour_file", "landmarks --contours {case}/c.csv --model {fx}/model.vtp -o {case}/c.csv", "is the input",
      [](auto d, auto fx) { fs::copy(fx / "seg/contours.csv", d / "c.csv"); });
  return c;
}

} // namespace

const std::vector<Case>& cases()
{
  static const std::vector<Case> c = makeCases();
  return c;
}

fs::path fixture()
{
  const char* base = std::getenv("TAGMESH_TEST_TMP");
  const fs::path dir = fs::path(base ? base : "/tmp") / "tagmesh-badinput-fixture";
  const fs::path lockFile = dir.string() + ".lock";
  const int fd = ::open(lockFile.c_str(), O_CREAT | O_RDWR, 0644);
  ::flock(fd, LOCK_EX);
  // Rebuilt when the tagmesh executable changes.
  const std::string stamp = std::to_string(fs::last_write_time(TAGMESH_EXE).time_since_epoch().count());
  if (read(dir / "done") != stamp) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string d = dir.string();
    run("-q phantom -o " + d + "/study --sa-slices 3 --la-slices 1 --frames 3 --matrix 96");
    run("-q phantom -o " + d + "/other --sa-slices 1 --la-slices 0 --frames 3 --matrix 64");
    run("-q segment " + d + "/study -o " + d + "/seg --no-pictures");
    const TriangleMesh model = readTriangleMesh(test::exampleData() / "lv_model.vtp");
    for (const char* ext : {"vtp", "vtk", "stl", "obj", "ply"})
      writeTriangleMesh(model, dir / (std::string("model.") + ext));
    run("-q landmarks --contours " + d + "/study/truth/contours.csv --model " + d + "/model.vtp -o " + d + "/lm");
    writeTetMeshVtu(boxTetMesh({10, 10, 10}, {4, 4, 4}), dir / "box.vtu");
    write(dir / "done", stamp);
  }
  ::flock(fd, LOCK_UN);
  ::close(fd);
  return dir;
}

} // namespace tagmesh::badinput
