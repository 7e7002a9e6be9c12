// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/cad_export.h"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_BSplineSurface.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <nlohmann/json.hpp>

#include <limits>

#include "io/atomic_file.h"
#include "io/detail/cad_step_names.h"

namespace telltale::io {
namespace {

constexpr double kMmPerM = 1000.0;  // OCCT's default STEP/IGES unit is the millimetre

// OCCT's translators print banners on stdout; a CLI run must keep stdout for itself.
void silence_occt() {
  static const bool done = [] {
    const Handle(Message_Messenger)& m = Message::DefaultMessenger();
    m->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    return true;
  }();
  (void)done;
}

TopoDS_Face make_face(const NamedGrid& ng) {
  const auto& g = ng.grid;
  if (g.ni < 2 || g.nj < 2) throw IoError("CAD export: grid '" + ng.name + "' needs at least 2 x 2 points");
  TColgp_Array2OfPnt pts(1, g.ni, 1, g.nj);
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i) {
      const Vec3& p = g.at(i, j);
      if (!p.allFinite()) throw IoError("CAD export: grid '" + ng.name + "' holds a non-finite coordinate");
      pts.SetValue(i + 1, j + 1, gp_Pnt(p.x() * kMmPerM, p.y() * kMmPerM, p.z() * kMmPerM));
    }
  GeomAPI_PointsToBSplineSurface fit;
  fit.Interpolate(pts);  // passes through every grid point (cubic, chord-length parameters)
  if (!fit.IsDone()) throw IoError("CAD export: B-spline interpolation failed for '" + ng.name + "'");
  BRepBuilderAPI_MakeFace mf(fit.Surface(), Precision::Confusion());
  if (!mf.IsDone()) throw IoError("CAD export: cannot build a face for '" + ng.name + "'");
  return mf.Face();
}

TopoDS_Shape read_shape(const std::filesystem::path& path) {
  silence_occt();
  const std::string ext = path.extension().string();
  const bool iges = ext == ".igs" || ext == ".iges" || ext == ".IGS" || ext == ".IGES";
  if (iges) {
    IGESControl_Reader r;
    if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
      throw IoError("cannot read IGES file '" + path.string() + "'");
    r.TransferRoots();
    return r.OneShape();
  }
  STEPControl_Reader r;
  if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
    throw IoError("cannot read STEP file '" + path.string() + "'");
  r.TransferRoots();
  return r.OneShape();
}

}  // namespace

void export_cad(const std::filesystem::path& path, const std::vector<NamedGrid>& sails, CadFormat format) {
  silence_occt();
  try {
    std::vector<TopoDS_Face> faces;
    for (const auto& s : sails) faces.push_back(make_face(s));
    write_via_temporary(path, [&](const std::filesystem::path& tmp) {
      if (format == CadFormat::kStep) return detail::write_named_step(tmp, sails, faces);
      IGESControl_Controller::Init();
      IGESControl_Writer w("MM", 0);
      for (const auto& f : faces) w.AddShape(f);
      w.ComputeModel();
      return w.Write(tmp.c_str());
    });
  } catch (const Standard_Failure& e) {
    throw IoError("CAD export of '" + path.string() + "' failed: " + e.GetMessageString());
  }
}

void write_cad_names(const std::filesystem::path& path, const std::vector<NamedGrid>& sails,
                     const std::string& cad_file_name) {
  auto xyz = [](const Vec3& p) { return nlohmann::json::array({p.x(), p.y(), p.z()}); };
  const std::string ext = std::filesystem::path(cad_file_name).extension().string();
  const bool step = ext == ".step" || ext == ".stp" || ext == ".STEP" || ext == ".STP";
  nlohmann::json doc = {{"format", "telltale-cad-names"},
                        {"version", 1},
                        {"cad_file", cad_file_name},
                        {"units", "m (GFF); the CAD file itself is in mm"},
                        {"faces", nlohmann::json::array()}};
  for (size_t k = 0; k < sails.size(); ++k) {
    const auto& g = sails[k].grid;
    doc["faces"].push_back(
        {{"index", k},
         {"name", sails[k].name},
         {"edges",
          {{"luff", "u = u_min"}, {"leech", "u = u_max"}, {"foot", "v = v_min"}, {"head", "v = v_max"}}},
         {"corners",
          {{"tack", xyz(g.at(0, 0))},
           {"clew", xyz(g.at(g.ni - 1, 0))},
           {"head", xyz(g.at(0, g.nj - 1))},
           {"peak", xyz(g.at(g.ni - 1, g.nj - 1))}}}});
    if (step) {  // the entity names export_cad wrote into the STEP file (cad_export.h)
      nlohmann::json& n = doc["faces"].back()["step_names"];
      n["face"] = sails[k].name;
      for (const char* e : {"luff", "leech", "foot", "head"}) n["edges"][e] = sails[k].name + ".edge." + e;
      for (const char* c : {"tack", "clew", "head", "peak"}) n["corners"][c] = sails[k].name + ".corner." + c;
    }
  }
  write_file_atomic(path, doc.dump(2) + "\n");
}

double max_deviation_from_cad_m(const std::filesystem::path& path, int face_index,
                                const std::vector<Vec3>& pts) {
  const TopoDS_Shape shape = read_shape(path);
  int k = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next(), ++k) {
    if (k != face_index) continue;
    const Handle(Geom_Surface) surf = BRep_Tool::Surface(TopoDS::Face(ex.Current()));
    double worst = 0.0;
    for (const auto& p : pts) {
      GeomAPI_ProjectPointOnSurf proj(gp_Pnt(p.x() * kMmPerM, p.y() * kMmPerM, p.z() * kMmPerM), surf);
      if (proj.NbPoints() == 0) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, proj.LowerDistance() / kMmPerM);
    }
    return worst;
  }
  throw IoError("CAD file '" + path.string() + "' has no face " + std::to_string(face_index));
}

int cad_face_count(const std::filesystem::path& path) {
  const TopoDS_Shape shape = read_shape(path);
  int n = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) ++n;
  return n;
}

}  // namespace telltale::io
