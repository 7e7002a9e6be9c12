// SPDX-License-Identifier: GPL-3.0-or-later
// The output-request table and the docs number format (io/project_fields.h).
#include <cstdio>

#include "io/project.h"
#include "io/project_fields.h"

namespace telltale::io {

const opt::EnumNames<ShapeFormat> kShapeFormatNames{{ShapeFormat::kObj, "obj"},
                                                    {ShapeFormat::kStl, "stl"},
                                                    {ShapeFormat::kVtp, "vtp"},
                                                    {ShapeFormat::kStep, "step"},
                                                    {ShapeFormat::kIges, "iges"}};

namespace {

opt::Table<OutputRequest> make_outputs() {
  using O = OutputRequest;
  // vtp_encoding is a boolean spelled as a string: choice 0 = binary.
  opt::Field<O> encoding;
  encoding.key = "vtp_encoding";
  encoding.label = "VTK encoding";
  encoding.type = opt::Type::kEnum;
  encoding.lo = 0;
  encoding.hi = 1;
  encoding.help = "VTK XML data encoding (base64)";
  encoding.choices = {"binary", "ascii"};
  encoding.get = [](const O& o) -> std::optional<double> { return o.binary_vtp ? 0.0 : 1.0; };
  encoding.set = [](O& o, std::optional<double> v) { o.binary_vtp = v.value_or(0.0) < 0.5; };
  return {
      opt::scalar<O>(
          "write_every", "Write every", "steps", 1, 100000, "a ParaView step every N steps (and the last)",
          [](auto& o) -> auto& { return o.write_every; }),
      encoding,
      opt::scalar<O>(
          "include_mould", "Export the mould", "", 0, 1, "also export the mould shape",
          [](auto& o) -> auto& { return o.include_mould; }),
  };
}

}  // namespace

const opt::Table<OutputRequest>& output_table() {
  static const opt::Table<OutputRequest> t = make_outputs();
  return t;
}

std::string doc_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  std::string s = buf;
  for (const char* e : {"e+0", "e+", "e-0"}) {
    const auto pos = s.find(e);
    if (pos == std::string::npos) continue;
    s.replace(pos, std::char_traits<char>::length(e), e[1] == '-' ? "e-" : "e");
    break;
  }
  return s;
}

}  // namespace telltale::io
