#include "cli/job_file.h"

#include <toml++/toml.h>

#include <cmath>
#include <map>
#include <set>

#include "core/errors.h"

namespace spiralcool::cli {

namespace {

/// Reads typed values out of one job file, every error naming the file, the section and the key.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(path_ + ": " + where + ": " + what);
  }

  void only(const toml::table& t, const std::string& section,
            const std::set<std::string>& keys) const {
    for (const auto& [k, v] : t)
      if (!keys.count(std::string(k.str())))
        fail("[" + section + "] " + std::string(k.str()),
             "unknown key (allowed: " + join(keys) + ")");
  }

  const toml::table* section(const toml::table& root, const std::string& name) const {
    const toml::node* n = root.get(name);
    if (!n) return nullptr;
    if (!n->is_table()) fail("[" + name + "]", "must be a table");
    return n->as_table();
  }

  bool number(const toml::table& t, const std::string& where, const char* key, double& out,
              bool positive = true) const {
    const toml::node* n = t.get(key);
    if (!n) return false;
    std::optional<double> v = n->value<double>();
    if (!n->is_number() || !v) fail(where + " " + key, "must be a number");
    if (!std::isfinite(*v) || (positive && !(*v > 0)))
      fail(where + " " + key,
           std::to_string(*v) + (positive ? "; must be a positive number" : "; must be finite"));
    out = *v;
    return true;
  }

  /// A number, or the string "auto" (none).
  bool number_or_auto(const toml::table& t, const std::string& where, const char* key,
                      std::optional<double>& out, bool positive = true) const {
    const toml::node* n = t.get(key);
    if (!n) return false;
    if (n->is_string()) {
      if (*n->value<std::string>() != "auto")
        fail(where + " " + key, "must be a number or \"auto\"");
      out.reset();
      return true;
    }
    double v = 0;
    number(t, where, key, v, positive);
    out = v;
    return true;
  }

  bool string(const toml::table& t, const std::string& where, const char* key, std::string& out,
              const std::set<std::string>& allowed = {}) const {
    const toml::node* n = t.get(key);
    if (!n) return false;
    if (!n->is_string()) fail(where + " " + key, "must be a string");
    out = *n->value<std::string>();
    if (!allowed.empty() && !allowed.count(out))
      fail(where + " " + key, "\"" + out + "\" (allowed: " + join(allowed) + ")");
    return true;
  }

  bool boolean(const toml::table& t, const std::string& where, const char* key, bool& out) const {
    const toml::node* n = t.get(key);
    if (!n) return false;
    if (!n->is_boolean()) fail(where + " " + key, "must be true or false");
    out = *n->value<bool>();
    return true;
  }

  template <size_t N>
  bool numbers(const toml::table& t, const std::string& where, const char* key,
               std::array<double, N>& out) const {
    const toml::node* n = t.get(key);
    if (!n) return false;
    const toml::array* a = n->as_array();
    if (!a || a->size() != N)
      fail(where + " " + key, "must be an array of " + std::to_string(N) + " numbers");
    for (size_t i = 0; i < N; ++i) {
      std::optional<double> v = (*a)[i].value<double>();
      if (!(*a)[i].is_number() || !v || !std::isfinite(*v))
        fail(where + " " + key, "must be an array of " + std::to_string(N) + " numbers");
      out[i] = *v;
    }
    return true;
  }

  static std::string join(const std::set<std::string>& s) {
    std::string out;
    for (const auto& k : s) out += (out.empty() ? "" : ", ") + k;
    return out;
  }

 private:
  std::string path_;
};

}  // namespace

Job embedded_job(const std::string& part) {
  Job j;
  j.mold = *find_mold_material("P20");
  if (part == "phone-cover") {
    // Case study II: PP in P20, D = 8, W = 21.4, l_m = 11.0; the cycle at which √(tK/ρc) = 11 mm.
    j.part_builtin = part;
    j.plastic = *find_plastic("PP");
    j.thickness_mm = 2.0;
    j.cycle_time_s = 14.97;
    j.bore_mm = 8.0;
    j.depth_mm = 11.0;
    j.pitch_mm = 21.4;
  } else {
    // Case study I: ABS in P20, t = 20 s, D = 10, l_m = 12.7, W = 20.
    j.part_builtin = part.empty() ? "helmet" : part;
    j.plastic = *find_plastic("ABS");
    j.thickness_mm = 2.5;
    j.cycle_time_s = 20.0;
    j.bore_mm = 10.0;
    j.depth_mm = 12.7;
    j.pitch_mm = 20.0;
  }
  return j;
}

Job read_job(const std::string& path) {
  Reader in(path);
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ": line " + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  const std::set<std::string> sections = {"part",     "material", "process", "channel",
                                          "tube",     "bender",   "mold",    "ejector_pin",
                                          "keep_out", "output"};
  for (const auto& [k, v] : root)
    if (!sections.count(std::string(k.str())))
      in.fail("[" + std::string(k.str()) + "]",
              "unknown section (allowed: " + Reader::join(sections) + ")");

  // [part] first: an embedded part brings its own defaults.
  std::string builtin, file;
  const toml::table* part = in.section(root, "part");
  if (part) {
    in.only(*part, "part", {"file", "builtin", "draw_direction", "thickness", "deflection"});
    in.string(*part, "[part]", "file", file);
    in.string(*part, "[part]", "builtin", builtin, {"helmet", "phone-cover"});
    if (!file.empty() && !builtin.empty()) in.fail("[part]", "give file or builtin, not both");
  }
  Job j = embedded_job(builtin);
  if (builtin.empty()) j.part_builtin.clear();
  j.part_file = file;
  if (!file.empty()) {
    // A file part: no case-study values; depth and pitch follow the rules unless given.
    j.depth_mm.reset();
    j.pitch_mm.reset();
  }
  if (part) {
    if (in.numbers(*part, "[part]", "draw_direction", j.draw) &&
        !(std::hypot(j.draw[0], j.draw[1], j.draw[2]) > 0))
      in.fail("[part] draw_direction", "must not be the zero vector");
    in.number(*part, "[part]", "thickness", j.thickness_mm);
    in.number(*part, "[part]", "deflection", j.deflection_mm);
  }

  if (const toml::table* m = in.section(root, "material")) {
    in.only(*m, "material", {"plastic", "mold", "eject_temp", "melt_temp"});
    auto material = [&](const char* key, bool plastic) {
      const toml::node* n = m->get(key);
      if (!n) return;
      if (n->is_string()) {
        const std::string name = *n->value<std::string>();
        if (plastic) {
          auto p = find_plastic(name);
          if (!p)
            in.fail(std::string("[material] ") + key,
                    "\"" + name + "\" is not in the library (docs/design-rules.md)");
          j.plastic = *p;
        } else {
          auto p = find_mold_material(name);
          if (!p)
            in.fail(std::string("[material] ") + key,
                    "\"" + name + "\" is not in the library (docs/design-rules.md)");
          j.mold = *p;
        }
      } else if (const toml::table* t = n->as_table()) {
        const std::string where = std::string("[material] ") + key + ".";
        if (plastic) {
          in.only(*t, std::string("material.") + key,
                  {"name", "density", "specific_heat", "melt_temp", "eject_temp"});
          PlasticMaterial p;
          p.name = "custom";
          in.string(*t, where, "name", p.name);
          double e = 0;
          if (!in.number(*t, where, "density", p.density) ||
              !in.number(*t, where, "specific_heat", p.specific_heat) ||
              !in.number(*t, where, "melt_temp", p.melt_temp, false) ||
              !in.number(*t, where, "eject_temp", e, false))
            in.fail(std::string("[material] ") + key,
                    "an inline plastic needs density, specific_heat, melt_temp and eject_temp");
          p.eject_temp = e;
          j.plastic = p;
        } else {
          in.only(*t, std::string("material.") + key,
                  {"name", "density", "specific_heat", "conductivity"});
          MoldMaterial p;
          p.name = "custom";
          in.string(*t, where, "name", p.name);
          if (!in.number(*t, where, "density", p.density) ||
              !in.number(*t, where, "specific_heat", p.specific_heat) ||
              !in.number(*t, where, "conductivity", p.conductivity))
            in.fail(std::string("[material] ") + key,
                    "an inline mold material needs density, specific_heat and conductivity");
          j.mold = p;
        }
      } else {
        in.fail(std::string("[material] ") + key, "must be a library name or an inline table");
      }
    };
    material("plastic", true);
    material("mold", false);
    double t = 0;
    if (in.number(*m, "[material]", "eject_temp", t, false)) j.plastic.eject_temp = t;
    if (in.number(*m, "[material]", "melt_temp", t, false)) j.plastic.melt_temp = t;
  }

  if (const toml::table* p = in.section(root, "process")) {
    in.only(*p, "process", {"cycle_time", "coolant_temp", "flow_lpm", "target_reynolds"});
    in.number(*p, "[process]", "cycle_time", j.cycle_time_s);
    in.number(*p, "[process]", "coolant_temp", j.coolant_temp_c, false);
    in.number(*p, "[process]", "flow_lpm", j.flow_lpm);
    double re = 0;
    if (in.number(*p, "[process]", "target_reynolds", re)) j.target_reynolds = re;
  }

  if (const toml::table* c = in.section(root, "channel")) {
    in.only(*c, "channel",
            {"bore", "depth", "pitch", "max_delta_t", "margin", "pattern", "linking",
             "depth_reduction", "max_pitch", "min_radius"});
    in.number(*c, "[channel]", "bore", j.bore_mm);
    in.number_or_auto(*c, "[channel]", "depth", j.depth_mm);
    in.number_or_auto(*c, "[channel]", "pitch", j.pitch_mm);
    in.number_or_auto(*c, "[channel]", "margin", j.margin_mm);
    in.number(*c, "[channel]", "max_delta_t", j.max_delta_t);
    in.number(*c, "[channel]", "max_pitch", j.max_pitch_bores);
    in.number(*c, "[channel]", "depth_reduction", j.depth_reduction, false);
    if (!(j.depth_reduction >= 0 && j.depth_reduction < 1))
      in.fail("[channel] depth_reduction", "must lie in [0, 1)");
    double r = 0;
    if (in.number(*c, "[channel]", "min_radius", r, false)) {
      if (r < 0) in.fail("[channel] min_radius", "must not be negative");
      j.min_radius_mm = r;
    }
    in.string(*c, "[channel]", "pattern", j.pattern, {"spiral", "fermat"});
    in.string(*c, "[channel]", "linking", j.linking, {"best", "drag", "winding"});
  }

  if (const toml::table* m = in.section(root, "mold")) {
    in.only(
        *m, "mold",
        {"block", "margin", "min_steel", "min_tube_gap", "parting_height", "parting_clearance"});
    if (const toml::node* b = m->get("block"); b && b->is_string()) {
      if (*b->value<std::string>() != "auto")
        in.fail("[mold] block", "must be \"auto\" or [xmin, ymin, zmin, xmax, ymax, zmax]");
    } else {
      std::array<double, 6> box{};
      if (in.numbers(*m, "[mold]", "block", box)) {
        for (int i = 0; i < 3; ++i)
          if (!(box[i] < box[i + 3]))
            in.fail("[mold] block", "each minimum must be below its maximum");
        j.block = box;
      }
    }
    in.number(*m, "[mold]", "margin", j.block_margin_mm, false);
    in.number(*m, "[mold]", "min_steel", j.min_steel_mm);
    in.number(*m, "[mold]", "min_tube_gap", j.min_tube_gap_mm);
    double v = 0;
    if (in.number(*m, "[mold]", "parting_height", v, false)) j.parting_height_mm = v;
    if (in.number(*m, "[mold]", "parting_clearance", v, false)) {
      if (v < 0) in.fail("[mold] parting_clearance", "must not be negative");
      j.parting_clearance_mm = v;
    }
  }

  if (const toml::node* pins = root.get("ejector_pin")) {
    const toml::array* a = pins->as_array();
    if (!a) in.fail("[[ejector_pin]]", "must be an array of tables ([[ejector_pin]])");
    for (size_t i = 0; i < a->size(); ++i) {
      const toml::table* t = (*a)[i].as_table();
      const std::string where = "[[ejector_pin]] " + std::to_string(i + 1);
      if (!t) in.fail(where, "must be a table");
      in.only(*t, "ejector_pin", {"at", "direction", "diameter", "clearance"});
      EjectorPin p;
      if (!in.numbers(*t, where, "at", p.at)) in.fail(where, "needs at = [x, y, z]");
      in.numbers(*t, where, "direction", p.direction);
      if (!(std::hypot(p.direction[0], p.direction[1], p.direction[2]) > 0))
        in.fail(where + " direction", "must not be the zero vector");
      in.number(*t, where, "diameter", p.diameter_mm);
      in.number(*t, where, "clearance", p.clearance_mm, false);
      if (p.clearance_mm < 0) in.fail(where + " clearance", "must not be negative");
      j.ejector_pins.push_back(p);
    }
  }

  // Sections of later stages: their keys and types are checked now, and they are echoed.
  if (const toml::table* t = in.section(root, "tube")) {
    in.only(*t, "tube", {"od", "wall", "material"});
    in.number(*t, "[tube]", "od", j.tube_od_mm);
    in.number(*t, "[tube]", "wall", j.tube_wall_mm);
    in.string(*t, "[tube]", "material", j.tube_material);
    if (!(2 * j.tube_wall_mm < j.tube_od_mm))
      in.fail("[tube] wall", "must be less than half the od");
  }
  if (const toml::table* t = in.section(root, "bender")) {
    in.only(*t, "bender",
            {"process", "min_clr", "dies", "clamp", "min_straight", "grip", "tail", "max_angle",
             "tolerance", "springback_fixed", "springback_per_deg", "elongation_per_bend",
             "rotation", "bend_from"});
    in.string(*t, "[bender]", "process", j.bender_process, {"freeform", "rotary-draw"});
    in.string(*t, "[bender]", "rotation", j.rotation, {"ccw", "cw"});
    in.string(*t, "[bender]", "bend_from", j.bend_from, {"start", "end"});
    double v = 0;
    if (in.number(*t, "[bender]", "min_clr", v)) j.min_clr_mm = v;
    in.number(*t, "[bender]", "tolerance", j.tolerance_mm);
    in.number(*t, "[bender]", "max_angle", j.max_angle_deg);
    for (auto [key, out] : {std::pair<const char*, double*>{"min_straight", &j.min_straight_mm},
                            {"grip", &j.grip_mm},
                            {"tail", &j.tail_mm},
                            {"springback_fixed", &j.springback_fixed_deg},
                            {"springback_per_deg", &j.springback_per_deg},
                            {"elongation_per_bend", &j.elongation_per_bend_mm}})
      in.number(*t, "[bender]", key, *out, false);
    for (double x : {j.min_straight_mm, j.grip_mm, j.tail_mm, j.elongation_per_bend_mm})
      if (x < 0) in.fail("[bender]", "lengths must not be negative");
    if (in.number(*t, "[bender]", "clamp", v, false)) j.clamp_mm = v;
    if (j.clamp_mm && *j.clamp_mm < 0) in.fail("[bender] clamp", "must not be negative");
    if (const toml::node* d = t->get("dies")) {
      const toml::array* a = d->as_array();
      if (!a || a->empty()) in.fail("[bender] dies", "must be an array of die radii (mm)");
      std::vector<double> dies;
      for (const auto& e : *a) {
        std::optional<double> r = e.value<double>();
        if (!e.is_number() || !r || !std::isfinite(*r) || !(*r > 0))
          in.fail("[bender] dies", "every die radius must be a positive number (mm)");
        dies.push_back(*r);
      }
      j.dies_mm = dies;
    }
  }
  if (const toml::node* k = root.get("keep_out")) {
    const toml::array* a = k->as_array();
    if (!a) in.fail("[[keep_out]]", "must be an array of tables ([[keep_out]])");
    for (size_t i = 0; i < a->size(); ++i) {
      const toml::table* t = (*a)[i].as_table();
      const std::string where = "[[keep_out]] " + std::to_string(i + 1);
      if (!t) in.fail(where, "must be a table");
      in.only(*t, "keep_out", {"box", "cylinder", "clearance"});
      KeepOutSpec z;
      const bool box = in.numbers(*t, where, "box", z.box);
      const toml::node* cyl = t->get("cylinder");
      if (box == (cyl != nullptr))
        in.fail(where, "give box = [...] or cylinder = {...}, one of them");
      if (box) {
        for (int c = 0; c < 3; ++c)
          if (!(z.box[c] < z.box[c + 3]))
            in.fail(where + " box", "each minimum must be below its maximum");
      } else {
        const toml::table* ct = cyl->as_table();
        if (!ct) in.fail(where + " cylinder", "must be an inline table {at, direction, diameter}");
        in.only(*ct, "keep_out.cylinder", {"at", "direction", "diameter"});
        z.is_box = false;
        if (!in.numbers(*ct, where + " cylinder", "at", z.at) ||
            !in.number(*ct, where + " cylinder", "diameter", z.diameter_mm))
          in.fail(where + " cylinder", "needs at = [x, y, z] and diameter");
        in.numbers(*ct, where + " cylinder", "direction", z.direction);
        if (!(std::hypot(z.direction[0], z.direction[1], z.direction[2]) > 0))
          in.fail(where + " cylinder direction", "must not be the zero vector");
      }
      in.number(*t, where, "clearance", z.clearance_mm, false);
      if (z.clearance_mm < 0) in.fail(where + " clearance", "must not be negative");
      j.keep_outs.push_back(z);
    }
  }

  if (const toml::table* o = in.section(root, "output")) {
    in.only(*o, "output", {"dir", "step", "drawings"});
    in.string(*o, "[output]", "dir", j.out_dir);
    in.boolean(*o, "[output]", "step", j.step);
    in.boolean(*o, "[output]", "drawings", j.drawings);
  }
  echo_job(j);
  return j;
}

void echo_job(Job& j) {
  using nlohmann::json;
  auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json("auto"); };
  json plastic = {{"name", j.plastic.name},
                  {"density", j.plastic.density},
                  {"specific_heat", j.plastic.specific_heat},
                  {"melt_temp", j.plastic.melt_temp},
                  {"eject_temp", j.plastic.eject_temp ? json(*j.plastic.eject_temp) : json()}};
  json pins = json::array();
  for (const auto& p : j.ejector_pins)
    pins.push_back({{"at", p.at},
                    {"direction", p.direction},
                    {"diameter", p.diameter_mm},
                    {"clearance", p.clearance_mm}});
  json keep_outs = json::array();
  for (const auto& z : j.keep_outs) {
    if (z.is_box)
      keep_outs.push_back({{"box", z.box}, {"clearance", z.clearance_mm}});
    else
      keep_outs.push_back(
          {{"cylinder", {{"at", z.at}, {"direction", z.direction}, {"diameter", z.diameter_mm}}},
           {"clearance", z.clearance_mm}});
  }
  j.echo = {
      {"part",
       {{"file", j.part_file},
        {"builtin", j.part_builtin},
        {"draw_direction", j.draw},
        {"thickness", j.thickness_mm},
        {"deflection", j.deflection_mm}}},
      {"material",
       {{"plastic", plastic},
        {"mold",
         {{"name", j.mold.name},
          {"density", j.mold.density},
          {"specific_heat", j.mold.specific_heat},
          {"conductivity", j.mold.conductivity}}}}},
      {"process",
       {{"cycle_time", j.cycle_time_s},
        {"coolant_temp", j.coolant_temp_c},
        {"flow_lpm", j.flow_lpm},
        {"target_reynolds", j.target_reynolds ? json(*j.target_reynolds) : json()}}},
      {"channel",
       {{"bore", j.bore_mm},
        {"depth", opt(j.depth_mm)},
        {"pitch", opt(j.pitch_mm)},
        {"margin", opt(j.margin_mm)},
        {"max_delta_t", j.max_delta_t},
        {"depth_reduction", j.depth_reduction},
        {"max_pitch", j.max_pitch_bores},
        {"min_radius", j.min_radius_mm},
        {"pattern", j.pattern},
        {"linking", j.linking}}},
      {"mold",
       {{"block", j.block ? json(*j.block) : json("auto")},
        {"margin", j.block_margin_mm},
        {"min_steel", j.min_steel_mm},
        {"min_tube_gap", j.min_tube_gap_mm},
        {"parting_height", j.parting_height_mm ? json(*j.parting_height_mm) : json("auto")},
        {"parting_clearance",
         j.parting_clearance_mm ? json(*j.parting_clearance_mm) : json("auto")}}},
      {"ejector_pin", pins},
      {"keep_out", keep_outs},
      {"tube", {{"od", j.tube_od_mm}, {"wall", j.tube_wall_mm}, {"material", j.tube_material}}},
      {"bender",
       {{"process", j.bender_process},
        {"min_clr", j.min_clr()},
        {"min_clr_from", j.min_clr_mm ? "given" : "default: 3 x od"},
        {"dies", j.dies()},
        {"dies_from", j.dies_mm.empty() ? "default: one die at min_clr" : "given"},
        {"clamp", j.clamp()},
        {"clamp_from", j.clamp_mm ? "given" : "default: 3 x od"},
        {"min_straight", j.min_straight_mm},
        {"tolerance", j.tolerance_mm},
        {"grip", j.grip_mm},
        {"tail", j.tail_mm},
        {"max_angle", j.max_angle_deg},
        {"springback_fixed", j.springback_fixed_deg},
        {"springback_per_deg", j.springback_per_deg},
        {"elongation_per_bend", j.elongation_per_bend_mm},
        {"rotation", j.rotation},
        {"bend_from", j.bend_from}}},
      {"output", {{"dir", j.out_dir}, {"step", j.step}, {"drawings", j.drawings}}}};
}

}  // namespace spiralcool::cli
