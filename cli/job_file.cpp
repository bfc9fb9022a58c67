#include "cli/job_file.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <variant>

#include "core/errors.h"
#include "core/samples/parts.h"
#include "export/tables.h"

namespace spiralcool::cli {

namespace {

using nlohmann::json;
using Point = std::array<double, 3>;
using Box = std::array<double, 6>;

// ---------------------------------------------------------------------------------------------
// What a key declaration holds.

/// The numbers a key accepts: finite, above lo (or at it, when closed), below hi (or at it).
struct Range {
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool lo_open = false, hi_open = false;
  bool holds(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// What a value outside the range is told.
  std::string rule() const {
    if (lo == 0 && lo_open && hi == HUGE_VAL) return "must be a positive number";
    if (lo == 0 && !lo_open && hi == HUGE_VAL) return "must not be negative";
    if (lo == -HUGE_VAL && hi == HUGE_VAL) return "must be finite";
    return std::string("must lie in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
           format_number(hi) + (hi_open ? ")" : "]");
  }
};
const Range kAny{};
const Range kPositive{0, HUGE_VAL, true, false};
const Range kNonNegative{0, HUGE_VAL, false, false};
const Range kFraction{0, 1, false, true};
const Range kBendAngle{0, 180, true, false};  // the contract's a ∈ (0, 180]
const Range kWaterTemp{10, 60, false, false};
/// The finest [bender] tolerance accepted (docs/job-file.md).
constexpr double kMinToleranceMm = 0.05;
/// A bore and a tube's inner diameter further apart than this disagree (tube sizes are given to
/// 0.01 mm).
constexpr double kBoreMatchMm = 0.005;

/// A key read by dedicated code (an inline table of its own).
struct ByHand {};

/// Whether a slot of type S is one a key of T can have: a material (an inline table) belongs to
/// the job, never to another table. (Slot's other alternatives for T are never instantiated.)
template <class T, class S>
constexpr bool kUsable = !std::is_same_v<S, ByHand> &&
                         (std::is_same_v<T, Job> || (!std::is_same_v<S, PlasticMaterial T::*> &&
                                                     !std::is_same_v<S, MoldMaterial T::*>));

/// Where a key's value goes in its target (Job, EjectorPin, KeepOutSpec, an inline material).
template <class T>
using Slot = std::variant<double T::*, std::optional<double> T::*, std::string T::*, bool T::*,
                          Point T::*, Box T::*, std::optional<Box> T::*, std::vector<double> T::*,
                          PlasticMaterial T::*, MoldMaterial T::*, ByHand>;

/// A key's default: a number, a word (or a library material's name), a flag, a point; none for
/// an optional ("auto", derived from other keys, or absent) and for a required key.
using Default = std::variant<std::monostate, double, std::string, bool, Point>;

/// Everything about a key but where it goes.
struct KeyInfo {
  const char* section = "";  ///< "channel"; "ejector_pin" for [[ejector_pin]]; "material.plastic"
  const char* name = "";
  Default fallback;
  Range range = kAny;              ///< a number's, or each array entry's
  std::vector<std::string> words;  ///< a string's allowed values; empty: any string
  /// An unset optional: "auto" (which the key also accepts as its value), or nullptr (null).
  const char* none = nullptr;
  const char* derived_from = nullptr;  ///< the default's description when derived from others
  const char* help = "";
  bool required = false;         ///< must be given (in an [[array]] entry or an inline table)
  bool nonzero = false;          ///< a direction: not the zero vector
  bool echoed = true;            ///< false: folded into another key's value when read
  bool from_job_folder = false;  ///< a path: relative to the job file's folder
};

template <class T>
struct Key : KeyInfo {
  Slot<T> slot = ByHand{};
  json (*derived)(const T&) = nullptr;  ///< the derived default, when there is one

  Key& need() {
    required = true;
    return *this;
  }
  Key& derive(json (*f)(const T&), const char* description) {
    derived = f;
    derived_from = description;
    return *this;
  }
  Key& folded() {
    echoed = false;
    return *this;
  }
  Key& automatic() {
    none = "auto";
    return *this;
  }
  Key& path() {
    from_job_folder = true;
    return *this;
  }
};

template <class T>
Key<T> key(const char* section, const char* name, Slot<T> slot, Default fallback,
           const char* help) {
  Key<T> k;
  k.section = section;
  k.name = name;
  k.slot = slot;
  k.fallback = std::move(fallback);
  k.help = help;
  return k;
}

/// A number within `range`.
template <class T>
Key<T> number(const char* section, const char* name, double T::*at, double fallback, Range range,
              const char* help) {
  Key<T> k = key<T>(section, name, at, fallback, help);
  k.range = range;
  return k;
}

/// An optional number: unset is "auto" (accepted as the value too) when `none` says so, else
/// absent (null in the echo).
template <class T>
Key<T> number(const char* section, const char* name, std::optional<double> T::*at, const char* none,
              Range range, const char* help) {
  Key<T> k = key<T>(section, name, at, std::monostate{}, help);
  k.range = range;
  k.none = none;
  return k;
}

/// A string: one of `words`, or any string when none are listed.
template <class T>
Key<T> word(const char* section, const char* name, std::string T::*at, const char* fallback,
            std::vector<std::string> words, const char* help) {
  Key<T> k = key<T>(section, name, at, std::string(fallback), help);
  k.words = std::move(words);
  return k;
}

template <class T>
Key<T> flag(const char* section, const char* name, bool T::*at, bool fallback, const char* help) {
  return key<T>(section, name, at, fallback, help);
}

/// [x, y, z]; a direction must not be the zero vector.
template <class T>
Key<T> point(const char* section, const char* name, Point T::*at, Default fallback,
             const char* help) {
  return key<T>(section, name, at, std::move(fallback), help);
}
template <class T>
Key<T> direction(const char* section, const char* name, Point T::*at, Point fallback,
                 const char* help) {
  Key<T> k = key<T>(section, name, at, fallback, help);
  k.nonzero = true;
  return k;
}

/// A library material's name or an inline table of its properties.
template <class T, class Material>
Key<T> material(const char* section, const char* name, Material T::*at, const char* fallback,
                const char* help) {
  return key<T>(section, name, at, std::string(fallback), help);
}

json three_od(const Job& j) {
  return 3.0 * j.tube_od_mm;
}
json one_die(const Job& j) {
  return std::vector<double>{j.min_clr()};
}

// ---------------------------------------------------------------------------------------------
// The keys. The contract (shared/design/contract.md, "Job file") names them; docs/job-file.md
// explains them.

const std::vector<Key<Job>>& job_keys() {
  static const std::vector<Key<Job>> keys = {
      // [part]
      word<Job>("part", "file", &Job::part_file, "", {},
                "a mesh or STEP file (relative to the job file's folder)")
          .path(),
      word<Job>("part", "builtin", &Job::part_builtin, "helmet", embedded_part_names(),
                "an embedded part; it brings its case-study job"),
      direction<Job>("part", "draw_direction", &Job::draw, {0, 0, 1},
                     "the mold-opening direction; the cavity lies on its + side"),
      number<Job>("part", "thickness", &Job::thickness_mm, 2.5, kPositive, "the part's wall, mm"),
      number<Job>("part", "deflection", &Job::deflection_mm, 0.1, kPositive,
                  "STEP tessellation: largest chord height, mm"),
      // [material]
      material<Job>("material", "plastic", &Job::plastic, "ABS",
                    "a library plastic or {density, specific_heat, melt_temp, eject_temp}"),
      material<Job>("material", "mold", &Job::mold, "P20",
                    "a library mold material or {density, specific_heat, conductivity}"),
      number<Job>("material", "eject_temp", &Job::eject_temp_c, nullptr, kAny,
                  "the plastic's ejection temperature, °C (over the named plastic's)")
          .folded(),
      number<Job>("material", "melt_temp", &Job::melt_temp_c, nullptr, kAny,
                  "the plastic's melt temperature, °C (over the named plastic's)")
          .folded(),
      // [process]
      number<Job>("process", "cycle_time", &Job::cycle_time_s, 20, kPositive,
                  "the molding cycle, s"),
      number<Job>("process", "coolant_temp", &Job::coolant_temp_c, 25, kWaterTemp,
                  "coolant inlet temperature, °C (water's properties are known 10-60 °C)"),
      number<Job>("process", "flow_lpm", &Job::flow_lpm, 6, kPositive, "coolant flow, l/min"),
      number<Job>("process", "target_reynolds", &Job::target_reynolds, nullptr, kPositive,
                  "a Reynolds number to size the flow for, instead of flow_lpm"),
      number<Job>("process", "max_coolant_rise", &Job::max_coolant_rise_c, 3, kPositive,
                  "the most the coolant may warm from inlet to outlet, °C"),
      flag<Job>("process", "latent_heat", &Job::latent_heat, false,
                "add the plastic's heat of crystallisation to the heat per cycle"),
      // [channel]
      number<Job>("channel", "bore", &Job::bore_mm, 10, kPositive,
                  "the coolant bore D, the tube's inner diameter, mm; given only [tube], its "
                  "od - 2 x wall"),
      number<Job>("channel", "depth", &Job::depth_mm, "auto", kPositive,
                  "l_m, the axis' depth below the part, mm; auto: the rules"),
      number<Job>("channel", "pitch", &Job::pitch_mm, "auto", kPositive,
                  "W, between neighbouring turns, mm; auto: the rules"),
      number<Job>("channel", "margin", &Job::margin_mm, "auto", kPositive,
                  "boundary distance of the outermost turn, mm; auto: W/2"),
      number<Job>("channel", "max_delta_t", &Job::max_delta_t, 10, kPositive,
                  "largest mold-surface temperature difference (Eq. 1), °C"),
      number<Job>("channel", "depth_reduction", &Job::depth_reduction, 0.1, kFraction,
                  "share taken off the diffusion depth for an auto depth"),
      number<Job>("channel", "max_pitch", &Job::max_pitch_bores, 3, kPositive,
                  "largest auto pitch, in bores"),
      number<Job>("channel", "max_standoff", &Job::max_standoff_mm, "auto", kNonNegative,
                  "how far a tube may leave the working surface outward (away from the part) "
                  "where the surface bends tighter than the bender, mm; auto: half the bend "
                  "radius; 0: never"),
      number<Job>("channel", "min_radius", &Job::min_radius_mm, 0, kNonNegative,
                  "no turn tighter than this, mm (the bender's radius applies anyway)"),
      word<Job>("channel", "pattern", &Job::pattern, "spiral", {"spiral", "fermat"},
                "one spiral per region, or an in-out Fermat double spiral"),
      word<Job>("channel", "linking", &Job::linking, "best", {"best", "drag", "winding", "rings"},
                "how turns are laid between contours (docs/cli.md)"),
      // [tube]
      number<Job>("tube", "od", &Job::tube_od_mm, 12, kPositive,
                  "outer diameter, mm; not given, the bore + 2 x wall"),
      number<Job>("tube", "wall", &Job::tube_wall_mm, 1, kPositive,
                  "wall, mm; less than half the od"),
      // The copper tube tempers of EN 12735-1 / EN 1057 (Cu-DHP, CW024A). Only the report uses the
      // name so far; springback and elongation come from [bender].
      word<Job>("tube", "material", &Job::tube_material, "Cu-DHP R220",
                {"Cu-DHP R220", "Cu-DHP R250", "Cu-DHP R290"},
                "copper tube: R220 annealed, R250 half-hard, R290 hard"),
      // [bender]
      word<Job>("bender", "process", &Job::bender_process, "freeform", {"freeform", "rotary-draw"},
                "free-form bending, or rotary-draw on dies"),
      number<Job>("bender", "min_clr", &Job::min_clr_mm, nullptr, kPositive,
                  "smallest centre-line radius, mm")
          .derive(three_od, "3 x od"),
      key<Job>("bender", "dies", &Job::dies_mm, std::monostate{},
               "rotary-draw die radii, mm (rotary-draw only)")
          .derive(one_die, "one die at min_clr"),
      number<Job>("bender", "clamp", &Job::clamp_mm, nullptr, kNonNegative,
                  "rotary-draw clamp length, mm (rotary-draw only)")
          .derive(three_od, "3 x od"),
      number<Job>("bender", "min_straight", &Job::min_straight_mm, 0, kNonNegative,
                  "shortest straight between bends, mm"),
      number<Job>("bender", "grip", &Job::grip_mm, 0, kNonNegative,
                  "straight held before the first bend, mm"),
      number<Job>("bender", "tail", &Job::tail_mm, 0, kNonNegative,
                  "straight held after the last bend, mm"),
      number<Job>("bender", "tolerance", &Job::tolerance_mm, 0.5, kPositive,
                  "centre line within this of the axis, mm"),
      number<Job>("bender", "max_angle", &Job::max_angle_deg, 180, kBendAngle,
                  "largest single bend, degrees; larger ones are split"),
      number<Job>("bender", "springback_fixed", &Job::springback_fixed_deg, 0, kAny,
                  "springback added to every bend, degrees"),
      number<Job>("bender", "springback_per_deg", &Job::springback_per_deg, 0, kAny,
                  "springback per degree of bend"),
      number<Job>("bender", "elongation_per_bend", &Job::elongation_per_bend_mm, 0, kNonNegative,
                  "feed taken up by each bend, mm"),
      word<Job>("bender", "rotation", &Job::rotation, "ccw", {"ccw", "cw"},
                "the sign of the machine's rotation"),
      word<Job>("bender", "bend_from", &Job::bend_from, "auto", {"auto", "start", "end"},
                "the tube end the bender starts from; auto: the end whose bend sequence is clear"),
      number<Job>("bender", "head_radius", &Job::head_radius_mm, 0, kNonNegative,
                  "the bending head's envelope round the feed axis, mm; 0: the stock alone"),
      number<Job>("bender", "head_length", &Job::head_length_mm, 0, kNonNegative,
                  "how far back along the stock the head's envelope reaches, mm"),
      // [mold]
      key<Job>("mold", "block", &Job::block, std::monostate{},
               "the mold block, mm; auto: the part's box + margin")
          .automatic(),
      number<Job>("mold", "margin", &Job::block_margin_mm, 40, kAny,
                  "the auto block's margin round the part, mm"),
      number<Job>("mold", "min_steel", &Job::min_steel_mm, 3, kPositive,
                  "steel between a tube and the part, mm"),
      number<Job>("mold", "min_tube_gap", &Job::min_tube_gap_mm, 3, kPositive,
                  "steel between two tubes, mm"),
      number<Job>("mold", "fitting_length", &Job::fitting_length_mm, 20, kPositive,
                  "the straight, square to its face, that every leg ends in beyond the block, mm"),
      number<Job>("mold", "parting_height", &Job::parting_height_mm, "auto", kAny,
                  "the parting plane along draw, mm; auto: the part's lowest point"),
      number<Job>("mold", "parting_clearance", &Job::parting_clearance_mm, "auto", kNonNegative,
                  "working surfaces end this far from the parting plane, mm; auto: W/2"),
      // [output]
      word<Job>("output", "dir", &Job::out_dir, "out", {}, "the output directory (--out wins)"),
      flag<Job>("output", "step", &Job::step, true, "write the STEP files"),
      flag<Job>("output", "drawings", &Job::drawings, true, "write the shop drawings"),
      flag<Job>("output", "suggest_tube", &Job::suggest_tube, true,
                "when coverage misses its target, lay the part out with smaller standard tubes "
                "and name the largest that reaches it"),
  };
  return keys;
}

/// [[ejector_pin]]: the pin is the half-line from `at` along `direction` (into the mold).
const std::vector<Key<EjectorPin>>& pin_keys() {
  static const std::vector<Key<EjectorPin>> keys = {
      point<EjectorPin>("ejector_pin", "at", &EjectorPin::at, Point{0, 0, 0},
                        "where the pin meets the part")
          .need(),
      direction<EjectorPin>("ejector_pin", "direction", &EjectorPin::direction, {0, 0, -1},
                            "into the mold"),
      number<EjectorPin>("ejector_pin", "diameter", &EjectorPin::diameter_mm, 6, kPositive, "mm"),
      number<EjectorPin>("ejector_pin", "clearance", &EjectorPin::clearance_mm, 3, kNonNegative,
                         "no tube's outer wall within this of the pin, mm"),
  };
  return keys;
}

/// [[keep_out]]: a box, or a cylinder {at, direction, diameter}, and a clearance round it.
const std::vector<Key<KeepOutSpec>>& keep_out_keys() {
  static const std::vector<Key<KeepOutSpec>> keys = {
      key<KeepOutSpec>("keep_out", "box", &KeepOutSpec::box, std::monostate{},
                       "a box no tube may enter (give box or cylinder), mm"),
      key<KeepOutSpec>("keep_out", "cylinder", ByHand{}, std::monostate{},
                       "a cylinder no tube may enter: {at, direction, diameter}"),
      number<KeepOutSpec>("keep_out", "clearance", &KeepOutSpec::clearance_mm, 0, kNonNegative,
                          "mm"),
      point<KeepOutSpec>("keep_out.cylinder", "at", &KeepOutSpec::at, Point{0, 0, 0},
                         "a point of the axis")
          .need(),
      direction<KeepOutSpec>("keep_out.cylinder", "direction", &KeepOutSpec::direction, {0, 0, -1},
                             "along the axis"),
      number<KeepOutSpec>("keep_out.cylinder", "diameter", &KeepOutSpec::diameter_mm, 0, kPositive,
                          "mm")
          .need(),
  };
  return keys;
}

/// An inline [material] plastic = {...}.
const std::vector<Key<PlasticMaterial>>& plastic_keys() {
  static const std::vector<Key<PlasticMaterial>> keys = {
      word<PlasticMaterial>("material.plastic", "name", &PlasticMaterial::name, "custom", {},
                            "a name for the report"),
      number<PlasticMaterial>("material.plastic", "density", &PlasticMaterial::density, 0,
                              kPositive, "kg/m³")
          .need(),
      number<PlasticMaterial>("material.plastic", "specific_heat", &PlasticMaterial::specific_heat,
                              0, kPositive, "J/(kg·K)")
          .need(),
      number<PlasticMaterial>("material.plastic", "melt_temp", &PlasticMaterial::melt_temp, 0, kAny,
                              "°C")
          .need(),
      number<PlasticMaterial>("material.plastic", "eject_temp", &PlasticMaterial::eject_temp,
                              nullptr, kAny, "°C")
          .need(),
      number<PlasticMaterial>("material.plastic", "latent_heat", &PlasticMaterial::latent_heat, 0,
                              kNonNegative, "J/kg, the heat of crystallisation (X_c·ΔH_f)"),
  };
  return keys;
}

/// An inline [material] mold = {...}.
const std::vector<Key<MoldMaterial>>& mold_keys() {
  static const std::vector<Key<MoldMaterial>> keys = {
      word<MoldMaterial>("material.mold", "name", &MoldMaterial::name, "custom", {},
                         "a name for the report"),
      number<MoldMaterial>("material.mold", "density", &MoldMaterial::density, 0, kPositive,
                           "kg/m³")
          .need(),
      number<MoldMaterial>("material.mold", "specific_heat", &MoldMaterial::specific_heat, 0,
                           kPositive, "J/(kg·K)")
          .need(),
      number<MoldMaterial>("material.mold", "conductivity", &MoldMaterial::conductivity, 0,
                           kPositive, "W/(m·K)")
          .need(),
  };
  return keys;
}

// ---------------------------------------------------------------------------------------------
// Defaults and echo, from the declarations.

std::string join(const std::vector<std::string>& words, const char* last = ", ") {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? last : ", ") + words[i];
  return out;
}

PlasticMaterial library_plastic(const std::string& name) {
  return *find_plastic(name);
}
MoldMaterial library_mold(const std::string& name) {
  return *find_mold_material(name);
}

template <class T>
void set_defaults(T& target, const std::vector<Key<T>>& keys) {
  for (const Key<T>& k : keys) {
    const Default& d = k.fallback;
    std::visit(
        [&](auto at) {
          if constexpr (kUsable<T, decltype(at)>) {
            auto& v = target.*at;
            using V = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<V, double> || std::is_same_v<V, bool> ||
                          std::is_same_v<V, Point>)
              v = std::holds_alternative<V>(d) ? std::get<V>(d) : V{};
            else if constexpr (std::is_same_v<V, std::string>)
              v = std::get<std::string>(d);
            else if constexpr (std::is_same_v<V, PlasticMaterial>)
              v = library_plastic(std::get<std::string>(d));
            else if constexpr (std::is_same_v<V, MoldMaterial>)
              v = library_mold(std::get<std::string>(d));
            else
              v = V{};
          }
        },
        k.slot);
  }
}

template <class T>
json echo_of(const T& target, const std::vector<Key<T>>& keys, const std::string& section);

json echo_value(const PlasticMaterial& m) {
  return echo_of(m, plastic_keys(), "material.plastic");
}
json echo_value(const MoldMaterial& m) {
  return echo_of(m, mold_keys(), "material.mold");
}
template <class V>
json echo_value(const V& v) {
  return json(v);
}

/// The keys of `section` as an object: each value as run; an unset optional as "auto", its
/// derived default (with "<key>_from") or null.
template <class T>
json echo_of(const T& target, const std::vector<Key<T>>& keys, const std::string& section) {
  json out = json::object();
  for (const Key<T>& k : keys) {
    if (section != k.section || !k.echoed) continue;
    std::visit(
        [&](auto at) {
          if constexpr (kUsable<T, decltype(at)>) {
            const auto& v = target.*at;
            using V = std::decay_t<decltype(v)>;
            bool unset = false;
            json value;
            if constexpr (std::is_same_v<V, std::optional<double>> ||
                          std::is_same_v<V, std::optional<Box>>) {
              unset = !v;
              if (v) value = json(*v);
            } else if constexpr (std::is_same_v<V, std::vector<double>>) {
              unset = v.empty();
              value = json(v);
            } else {
              value = echo_value(v);
            }
            if (k.derived) {
              out[k.name] = unset ? k.derived(target) : value;
              out[std::string(k.name) + "_from"] =
                  unset ? std::string("default: ") + k.derived_from : std::string("given");
            } else {
              out[k.name] = !unset ? value : k.none ? json(k.none) : json();
            }
          }
        },
        k.slot);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Reading, from the declarations.

/// A table of the job file, as messages name it.
struct Place {
  explicit Place(std::string where_, std::string sep_ = " ", std::string kind_ = "")
      : where(std::move(where_)), sep(std::move(sep_)), kind(std::move(kind_)) {}
  std::string where;  ///< "[channel]", "[[ejector_pin]] 2", "[material] plastic"
  std::string sep;    ///< between `where` and a key's name
  std::string kind;   ///< what the table is, for "needs" messages: "an inline plastic "
  std::string key(const std::string& name) const { return where + sep + name; }
};

/// Reads typed values out of one job file, every error naming the file, the section and the key.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(path_ + ": " + where + ": " + what);
  }

  const toml::table* section(const toml::table& root, const std::string& name) const {
    const toml::node* n = root.get(name);
    if (!n) return nullptr;
    if (!n->is_table()) fail("[" + name + "]", "must be a table");
    return n->as_table();
  }

  /// Calls each(table, "[[name]] n") for every table of the array of tables [[name]].
  template <class Each>
  void each_table(const toml::table& root, const std::string& name, Each each) const {
    const toml::node* n = root.get(name);
    if (!n) return;
    const std::string what = "[[" + name + "]]";
    const toml::array* a = n->as_array();
    if (!a) fail(what, "must be an array of tables (" + what + ")");
    for (size_t i = 0; i < a->size(); ++i) {
      const std::string where = what + " " + std::to_string(i + 1);
      const toml::table* t = (*a)[i].as_table();
      if (!t) fail(where, "must be a table");
      each(*t, where);
    }
  }

  /// Refuses every key of `t` that `keys` do not declare for `section`.
  template <class T>
  void only(const toml::table& t, const std::vector<Key<T>>& keys, const std::string& section,
            const Place& place) const {
    std::set<std::string> names;
    for (const Key<T>& k : keys)
      if (section == k.section) names.insert(k.name);
    for (const auto& [name, value] : t)
      if (!names.count(std::string(name.str())))
        fail(place.key(std::string(name.str())),
             "unknown key (allowed: " + join({names.begin(), names.end()}) + ")");
  }

  /// Reads every key of `section` that `t` holds into `target`, recording each in `given`;
  /// `skip` keys are left to the caller. Refuses unknown keys, and a table without its required
  /// keys.
  template <class T>
  void read(const toml::table& t, const std::vector<Key<T>>& keys, const std::string& section,
            const Place& place, T& target, std::map<std::string, std::string>* given = nullptr,
            const std::set<std::string>& skip = {}) const {
    only(t, keys, section, place);
    std::vector<std::string> required;
    bool missing = false;
    for (const Key<T>& k : keys) {
      if (section != k.section) continue;
      if (k.required) required.push_back(k.name + shape(k.slot));
      const toml::node* n = t.get(k.name);
      if (!n) {
        missing = missing || k.required;
        continue;
      }
      if (skip.count(k.name)) continue;
      const std::string at = place.key(k.name);
      std::visit(
          [&](auto member) {
            if constexpr (kUsable<T, decltype(member)>) take(*n, k, at, target.*member);
          },
          k.slot);
      if (given) (*given)[section + "." + k.name] = path_ + ": " + at;
    }
    if (missing) fail(place.where, place.kind + "needs " + join(required, " and "));
  }

 private:
  template <class T>
  static std::string shape(const Slot<T>& slot) {
    if (std::holds_alternative<Point T::*>(slot)) return " = [x, y, z]";
    return "";
  }

  double finite_number(const toml::node& n, const KeyInfo& k, const std::string& at) const {
    std::optional<double> v = n.value<double>();
    if (!n.is_number() || !v) fail(at, "must be a number");
    if (!k.range.holds(*v)) fail(at, format_number(*v) + "; " + k.range.rule());
    return *v;
  }

  template <size_t N>
  std::array<double, N> numbers(const toml::node& n, const std::string& at) const {
    const toml::array* a = n.as_array();
    const std::string want = "must be an array of " + std::to_string(N) + " numbers";
    if (!a || a->size() != N) fail(at, want);
    std::array<double, N> out{};
    for (size_t i = 0; i < N; ++i) {
      std::optional<double> v = (*a)[i].value<double>();
      if (!(*a)[i].is_number() || !v || !std::isfinite(*v)) fail(at, want);
      out[i] = *v;
    }
    return out;
  }

  void take(const toml::node& n, const KeyInfo& k, const std::string& at, double& out) const {
    out = finite_number(n, k, at);
  }
  void take(const toml::node& n, const KeyInfo& k, const std::string& at,
            std::optional<double>& out) const {
    if (k.none && n.is_string()) {
      if (*n.value<std::string>() != k.none)
        fail(at, std::string("must be a number or \"") + k.none + "\"");
      out.reset();
      return;
    }
    out = finite_number(n, k, at);
  }
  void take(const toml::node& n, const KeyInfo& k, const std::string& at, std::string& out) const {
    if (!n.is_string()) fail(at, "must be a string");
    out = *n.value<std::string>();
    if (!k.words.empty() && std::find(k.words.begin(), k.words.end(), out) == k.words.end())
      fail(at, "\"" + out + "\" (allowed: " + join(k.words) + ")");
    if (k.from_job_folder) {
      if (out.empty()) fail(at, "must not be empty");
      const std::filesystem::path p(out);
      if (p.is_relative()) out = (std::filesystem::path(path_).parent_path() / p).string();
    }
  }
  void take(const toml::node& n, const KeyInfo&, const std::string& at, bool& out) const {
    if (!n.is_boolean()) fail(at, "must be true or false");
    out = *n.value<bool>();
  }
  void take(const toml::node& n, const KeyInfo& k, const std::string& at, Point& out) const {
    out = numbers<3>(n, at);
    if (k.nonzero && !(std::hypot(out[0], out[1], out[2]) > 0))
      fail(at, "must not be the zero vector");
  }
  void take(const toml::node& n, const KeyInfo&, const std::string& at, Box& out) const {
    out = numbers<6>(n, at);
    for (int i = 0; i < 3; ++i)
      if (!(out[i] < out[i + 3])) fail(at, "each minimum must be below its maximum");
  }
  void take(const toml::node& n, const KeyInfo& k, const std::string& at,
            std::optional<Box>& out) const {
    if (n.is_string()) {
      if (*n.value<std::string>() != "auto")
        fail(at, "must be \"auto\" or [xmin, ymin, zmin, xmax, ymax, zmax]");
      out.reset();
      return;
    }
    Box b{};
    take(n, k, at, b);
    out = b;
  }
  void take(const toml::node& n, const KeyInfo&, const std::string& at,
            std::vector<double>& out) const {
    const toml::array* a = n.as_array();
    if (!a || a->empty()) fail(at, "must be an array of die radii (mm)");
    out.clear();
    for (const auto& e : *a) {
      std::optional<double> r = e.value<double>();
      if (!e.is_number() || !r || !kPositive.holds(*r))
        fail(at, "every die radius must be a positive number (mm)");
      out.push_back(*r);
    }
  }
  void take(const toml::node& n, const KeyInfo&, const std::string& at,
            PlasticMaterial& out) const {
    out = material(n, at, "plastic", plastic_keys(), "material.plastic", find_plastic);
  }
  void take(const toml::node& n, const KeyInfo&, const std::string& at, MoldMaterial& out) const {
    out = material(n, at, "mold material", mold_keys(), "material.mold", find_mold_material);
  }

  /// A library name, or an inline table of the material's properties.
  template <class M>
  M material(const toml::node& n, const std::string& at, const char* what,
             const std::vector<Key<M>>& keys, const char* section,
             std::optional<M> (*find)(const std::string&)) const {
    if (n.is_string()) {
      const std::string name = *n.value<std::string>();
      std::optional<M> m = find(name);
      if (!m) fail(at, "\"" + name + "\" is not in the library (docs/design-rules.md)");
      return *m;
    }
    const toml::table* t = n.as_table();
    if (!t) fail(at, "must be a library name or an inline table");
    M m;
    set_defaults(m, keys);
    read(*t, keys, section, Place{at, ".", std::string("an inline ") + what + " "}, m);
    return m;
  }

  std::string path_;
};

std::set<std::string> sections() {
  std::set<std::string> out = {"ejector_pin", "keep_out"};
  for (const auto& k : job_keys()) out.insert(k.section);
  return out;
}

/// The defaults of a part file (no case-study values: depth and pitch by the rules).
Job file_job(const std::string& file) {
  Job j;
  j.part_builtin.clear();
  j.part_file = file;
  return j;
}

/// The job's part, and the defaults the job's other keys go over: the command line's `part`
/// when given (the job's [part] file or builtin then only leaves a warning), else the job's
/// [part] file or builtin, else helmet.
Job defaults_of_part(const Reader& in, const toml::table& root, const std::string& part) {
  Job named;
  if (const toml::table* t = in.section(root, "part"))
    in.read(*t, job_keys(), "part", Place{"[part]"}, named, &named.given);
  const bool file = named.given.count("part.file"), builtin = named.given.count("part.builtin");
  if (file && builtin) in.fail("[part]", "give file or builtin, not both");
  if (!part.empty()) {
    Job j = part_job(part);
    if (file || builtin)
      j.warnings.push_back(
          in.path() + ": [part] " +
          (file ? "file = \"" + named.part_file : "builtin = \"" + named.part_builtin) +
          "\" is overridden by " + part + " from the command line");
    return j;
  }
  Job j = file ? file_job(named.part_file) : embedded_job(builtin ? named.part_builtin : "helmet");
  for (const char* k : {"part.file", "part.builtin"})
    if (named.given.count(k)) j.given[k] = named.given[k];
  return j;
}

/// One [[keep_out]]: a box or a cylinder, one of them.
KeepOutSpec read_keep_out(const Reader& in, const toml::table& t, const std::string& where) {
  KeepOutSpec z;
  in.read(t, keep_out_keys(), "keep_out", Place{where}, z);
  const toml::node* cylinder = t.get("cylinder");
  if (t.contains("box") == (cylinder != nullptr))
    in.fail(where, "give box = [...] or cylinder = {...}, one of them");
  if (cylinder) {
    const toml::table* c = cylinder->as_table();
    if (!c) in.fail(where + " cylinder", "must be an inline table {at, direction, diameter}");
    z.is_box = false;
    in.read(*c, keep_out_keys(), "keep_out.cylinder", Place{where + " cylinder"}, z);
  }
  return z;
}

// ---------------------------------------------------------------------------------------------
// The table as text, for `spiralcool run --list-keys`.

std::string default_text(const KeyInfo& k) {
  if (k.required) return "(required)";
  if (const auto* v = std::get_if<double>(&k.fallback)) return format_number(*v);
  if (const auto* v = std::get_if<bool>(&k.fallback)) return *v ? "true" : "false";
  if (const auto* v = std::get_if<std::string>(&k.fallback)) return "\"" + *v + "\"";
  if (const auto* v = std::get_if<Point>(&k.fallback))
    return "[" + format_number((*v)[0]) + ", " + format_number((*v)[1]) + ", " +
           format_number((*v)[2]) + "]";
  if (k.derived_from) return k.derived_from;
  if (k.none) return k.none;
  return "(none)";
}

template <class T>
std::string accepts(const Key<T>& k) {
  std::vector<std::string> words;
  for (const auto& w : k.words) words.push_back("\"" + w + "\"");
  if (!words.empty()) return join(words, " or ");
  const Range& r = k.range;
  std::string number = r.lo == 0 && r.lo_open && r.hi == HUGE_VAL    ? "a number > 0"
                       : r.lo == 0 && !r.lo_open && r.hi == HUGE_VAL ? "a number >= 0"
                       : r.lo == -HUGE_VAL && r.hi == HUGE_VAL
                           ? "a number"
                           : std::string("a number in ") + (r.lo_open ? "(" : "[") +
                                 format_number(r.lo) + ", " + format_number(r.hi) +
                                 (r.hi_open ? ")" : "]");
  return std::visit(
      [&](auto at) -> std::string {
        using S = decltype(at);
        if constexpr (std::is_same_v<S, double T::*>) return number;
        if constexpr (std::is_same_v<S, std::optional<double> T::*>)
          return number + (k.none ? std::string(" or \"") + k.none + "\"" : "");
        if constexpr (std::is_same_v<S, std::string T::*>) return "a string";
        if constexpr (std::is_same_v<S, bool T::*>) return "true or false";
        if constexpr (std::is_same_v<S, Point T::*>)
          return k.nonzero ? "[x, y, z], not zero" : "[x, y, z]";
        if constexpr (std::is_same_v<S, Box T::*>) return "[xmin, ymin, zmin, xmax, ymax, zmax]";
        if constexpr (std::is_same_v<S, std::optional<Box> T::*>)
          return "[xmin, ymin, zmin, xmax, ymax, zmax] or \"auto\"";
        if constexpr (std::is_same_v<S, std::vector<double> T::*>) return "[radius, ...], each > 0";
        if constexpr (std::is_same_v<S, PlasticMaterial T::*> ||
                      std::is_same_v<S, MoldMaterial T::*>)
          return "a library name or an inline table";
        return "an inline table";
      },
      k.slot);
}

/// "[channel] bore", "[[ejector_pin]] at", "[[keep_out]] cylinder.at", "[material] plastic.name".
std::string row_name(const std::string& section, const std::string& name) {
  if (section == "ejector_pin" || section == "keep_out") return "[[" + section + "]] " + name;
  if (section == "keep_out.cylinder") return "[[keep_out]] cylinder." + name;
  const size_t dot = section.find('.');
  if (dot != std::string::npos)
    return "[" + section.substr(0, dot) + "] " + section.substr(dot + 1) + "." + name;
  return "[" + section + "] " + name;
}

template <class T>
void add_rows(std::string& out, const std::vector<Key<T>>& keys) {
  for (const Key<T>& k : keys)
    out += "| `" + row_name(k.section, k.name) + "` | " + default_text(k) + " | " + accepts(k) +
           " | " + k.help + " |\n";
}

}  // namespace

std::string job_keys_table() {
  std::string out = "| key | default | accepts | meaning |\n|---|---|---|---|\n";
  add_rows(out, job_keys());
  add_rows(out, plastic_keys());
  add_rows(out, mold_keys());
  add_rows(out, pin_keys());
  add_rows(out, keep_out_keys());
  return out;
}

EjectorPin::EjectorPin() {
  set_defaults(*this, pin_keys());
}

KeepOutSpec::KeepOutSpec() {
  set_defaults(*this, keep_out_keys());
}

Job::Job() {
  set_defaults(*this, job_keys());
}

std::string Job::where(const std::string& section_key) const {
  if (auto it = given.find(section_key); it != given.end()) return it->second;
  const size_t dot = section_key.find('.');
  return "[" + section_key.substr(0, dot) + "] " + section_key.substr(dot + 1);
}

bool is_embedded_part(const std::string& name) {
  const auto names = embedded_part_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

Job embedded_job(const std::string& part) {
  Job j;
  j.mold = library_mold("P20");
  if (part == "phone-cover") {
    // Case study II: PP in P20, D = 8, W = 21.4, l_m = 11.0; the cycle at which √(tK/ρc) = 11 mm.
    j.part_builtin = part;
    j.plastic = library_plastic("PP");
    j.thickness_mm = 2.0;
    j.cycle_time_s = 14.97;
    j.bore_mm = 8.0;
    j.depth_mm = 11.0;
    j.pitch_mm = 21.4;
  } else {
    // Case study I: ABS in P20, t = 20 s, D = 10, l_m = 12.7, W = 20.
    j.part_builtin = part.empty() ? "helmet" : part;
    j.plastic = library_plastic("ABS");
    j.thickness_mm = 2.5;
    j.cycle_time_s = 20.0;
    j.bore_mm = 10.0;
    j.depth_mm = 12.7;
    j.pitch_mm = 20.0;
    // Its coolant: water at 25 °C at Re = 10^5, as the paper simulated it (42 l/min in a 10 mm
    // bore).
    j.target_reynolds = 1e5;
  }
  return j;
}

Job part_job(const std::string& part) {
  std::error_code ec;
  // A file of that name in the working directory wins over the embedded part.
  Job j = is_embedded_part(part) && !std::filesystem::exists(part, ec) ? embedded_job(part)
                                                                       : file_job(part);
  match_bore_and_tube(j);
  return j;
}

Job read_job(const std::string& path, const std::string& part) {
  Reader in(path);
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ": line " + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  const std::set<std::string> known = sections();
  for (const auto& [name, value] : root)
    if (!known.count(std::string(name.str())))
      in.fail("[" + std::string(name.str()) + "]",
              "unknown section (allowed: " + join({known.begin(), known.end()}) + ")");

  Job j = defaults_of_part(in, root, part);
  for (const std::string& s : known)
    if (const toml::table* t =
            s != "ejector_pin" && s != "keep_out" ? in.section(root, s) : nullptr)
      in.read(*t, job_keys(), s, Place{"[" + s + "]"}, j, &j.given, {"file", "builtin"});
  if (j.eject_temp_c) j.plastic.eject_temp = *j.eject_temp_c;
  if (j.melt_temp_c) j.plastic.melt_temp = *j.melt_temp_c;
  in.each_table(root, "ejector_pin", [&](const toml::table& t, const std::string& where) {
    EjectorPin p;
    in.read(t, pin_keys(), "ejector_pin", Place{where}, p);
    j.ejector_pins.push_back(p);
  });
  in.each_table(root, "keep_out", [&](const toml::table& t, const std::string& where) {
    j.keep_outs.push_back(read_keep_out(in, t, where));
  });
  match_bore_and_tube(j);
  check_job(j);
  echo_job(j);
  return j;
}

void match_bore_and_tube(Job& j) {
  // A wall of half the od or more has no inside to match: check_job names the wall.
  if (!(2 * j.tube_wall_mm < j.tube_od_mm)) return;
  const bool bore = j.given.count("channel.bore"), od = j.given.count("tube.od");
  const double id = j.tube_inner_mm();
  auto mm = [](double v) { return format_number(v) + " mm"; };
  if (bore && od) {
    if (std::abs(id - j.bore_mm) > kBoreMatchMm)
      throw InputError(j.where("channel.bore") + ": " + mm(j.bore_mm) +
                       " is not the tube's inner diameter (" + j.where("tube.od") + ": od " +
                       mm(j.tube_od_mm) + " - 2 x wall " + mm(j.tube_wall_mm) + " = " + mm(id) +
                       "): the coolant runs in the tube; give the bore or the tube's od, or make "
                       "them agree");
  } else if (od) {
    // check_job refuses a wall of half the od or more, naming it.
    if (id > 0) j.bore_mm = id;
  } else {
    j.tube_od_mm = j.bore_mm + 2 * j.tube_wall_mm;
  }
}

void check_job(const Job& j) {
  auto fail = [](const std::string& where, const std::string& what) {
    throw InputError(where + ": " + what);
  };
  auto mm = [](double v) { return format_number(v) + " mm"; };
  // Of two keys that must agree, name the one that was given.
  auto either = [&j](const char* a, const char* b) {
    return j.where(j.given.count(a) || !j.given.count(b) ? a : b);
  };
  if (!(2 * j.tube_wall_mm < j.tube_od_mm))
    fail(either("tube.wall", "tube.od"), "the wall (" + mm(j.tube_wall_mm) +
                                             ") must be less than half the od (" +
                                             mm(j.tube_od_mm) + ")");
  // Settings the process would ignore are refused rather than dropped.
  if (j.bender_process != "rotary-draw") {
    for (const char* k : {"bender.dies", "bender.clamp"})
      if (j.given.count(k))
        fail(j.where(k), "only for the rotary-draw process, and the bender is " + j.bender_process +
                             " (" + j.where("bender.process") + ")");
  } else if (j.min_clr_mm && !j.dies_mm.empty()) {
    const double largest = *std::max_element(j.dies_mm.begin(), j.dies_mm.end());
    if (*j.min_clr_mm > largest) {
      std::vector<std::string> dies;
      for (double d : j.dies_mm) dies.push_back(format_number(d));
      fail(j.where("bender.min_clr"),
           mm(*j.min_clr_mm) + " is larger than every die (" + join(dies) +
               " mm): a rotary-draw bender bends on its dies; drop min_clr or add a die");
    }
  }
  // The design rules' own limits on a depth or pitch as given, said in the job's words (the rules
  // check them again, and derived values, with their own message).
  if (j.depth_mm && !(*j.depth_mm > 0.5 * j.bore_mm))
    fail(j.where("channel.depth"), mm(*j.depth_mm) + " is not more than half the bore (" +
                                       mm(0.5 * j.bore_mm) +
                                       "): the channel would break through the mold surface");
  if (j.depth_mm && *j.depth_mm < 0.5 * j.tube_od_mm + j.min_steel_mm)
    fail(j.where("channel.depth"),
         mm(*j.depth_mm) + " leaves less than [mold] min_steel (" + mm(j.min_steel_mm) +
             ") between the tube's wall ([tube] od " + mm(j.tube_od_mm) + ": " +
             mm(0.5 * j.tube_od_mm) + " off the axis) and the part; at least " +
             mm(0.5 * j.tube_od_mm + j.min_steel_mm));
  if (j.pitch_mm && *j.pitch_mm < j.bore_mm)
    fail(j.where("channel.pitch"), mm(*j.pitch_mm) + " is less than the bore (" + mm(j.bore_mm) +
                                       "): neighbouring channels would overlap");
  // A fit's cost grows without bound as its tolerance shrinks (0.02 mm: 47 s on the helmet, 1e-6:
  // 24 GB): below what a bender holds, it is refused rather than left to run.
  if (j.tolerance_mm < kMinToleranceMm)
    fail(j.where("bender.tolerance"),
         mm(j.tolerance_mm) + " is finer than " + mm(kMinToleranceMm) +
             ", below what a tube bender holds; the fit would run without bound");
  // Tubes a pitch apart need their OD and the gap between them.
  if (j.pitch_mm && *j.pitch_mm < j.tube_od_mm + j.min_tube_gap_mm)
    fail(j.where("channel.pitch"),
         mm(*j.pitch_mm) + " is less than the tube's OD ([tube] od " + mm(j.tube_od_mm) +
             ") and the gap between tubes ([mold] min_tube_gap " + mm(j.min_tube_gap_mm) +
             "): neighbouring turns' tubes would touch");
}

void echo_job(Job& j) {
  j.echo = json::object();
  for (const std::string& s : sections()) {
    if (s == "ejector_pin" || s == "keep_out") continue;
    j.echo[s] = echo_of(j, job_keys(), s);
  }
  json pins = json::array();
  for (const EjectorPin& p : j.ejector_pins) pins.push_back(echo_of(p, pin_keys(), "ejector_pin"));
  json zones = json::array();
  for (const KeepOutSpec& z : j.keep_outs) {
    json e = echo_of(z, keep_out_keys(), "keep_out");
    if (z.is_box)
      e.erase("cylinder");
    else
      e = {{"cylinder", echo_of(z, keep_out_keys(), "keep_out.cylinder")},
           {"clearance", e["clearance"]}};
    zones.push_back(e);
  }
  j.echo["ejector_pin"] = pins;
  j.echo["keep_out"] = zones;
}

}  // namespace spiralcool::cli
