#include "server/json/scaling_json.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "engine/core/errors.hpp"
#include "engine/core/number_text.hpp"
#include "scaling/actuator_sizing.hpp"
#include "scaling/atmosphere.hpp"
#include "scaling/hinge_power.hpp"
#include "scaling/paper_example.hpp"
#include "scaling/scale_ratios.hpp"
#include "scaling/scaling_error.hpp"
#include "scaling/similarity_check.hpp"
#include "scaling/similarity_groups.hpp"
#include "scaling/units.hpp"
#include "scaling/wing_description.hpp"

namespace flutterlab::server {
using nlohmann::json;
namespace sc = flutterlab::scaling;

namespace {

using opt = std::optional<double>;
using Errors = std::vector<InputError>;

constexpr sc::Dimensions length_dims{0, 1, 0}, frequency_dims{0, 0, -1}, velocity_dims{0, 1, -1},
    mass_dims{1, 0, 0}, mass_per_span_dims{1, -1, 0}, density_dims{1, -3, 0}, inertia_per_span_dims{1, 1, 0},
    force_dims{1, 1, -2}, pressure_dims{1, -1, -2}, viscosity_dims{1, -1, -1};

enum class Sign { any, positive, nonnegative };

json number_or_null(opt x) { return x && std::isfinite(*x) ? json(*x) : json(nullptr); }

// ------------------------------------------------------------------------------------------------
// Strict reading of one JSON object: every key must be read by the parser (else "unknown field");
// dimensional values are found by their unit tail and converted to SI.
// Bounds on what one request may ask, so that no answer grows without limit: a list of altitudes
// (or of any quantity) answers a block per value; a history answers several columns per sample.
constexpr std::size_t max_quantity_values = 1000;
constexpr std::size_t max_history_samples = 20000;

class Fields {
 public:
  Fields(const json* obj, std::string path, Errors& errors)
      : obj_(obj), path_(std::move(path)), errors_(errors) {
    if (obj_ && !obj_->is_object()) {
      errors_.push_back({path_, "must be an object, got " + std::string(obj_->type_name())});
      obj_ = nullptr;
    }
  }

  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool present() const { return obj_ != nullptr; }
  bool has(const std::string& key) const { return obj_ && obj_->contains(key); }
  void error(const std::string& key, std::string message) {
    errors_.push_back({field(key), std::move(message)});
  }

  /// The dotted path of the field that gave a library base name ("speed" -> "model.speed_ft_s").
  std::string key_of(const std::string& base) const {
    const auto it = base_keys_.find(base);
    return field(it != base_keys_.end() ? it->second : base);
  }
  /// The key in this object that gave a base name ("semichord" -> "semichord_in").
  std::string key_name(const std::string& base) const {
    const auto it = base_keys_.find(base);
    return it != base_keys_.end() ? it->second : base;
  }
  void alias(const std::string& base, const std::string& other_base) {
    const auto it = base_keys_.find(other_base);
    if (it != base_keys_.end()) base_keys_[base] = it->second;
  }

  opt number(const std::string& key, Sign sign = Sign::any) {
    known_.push_back(key);
    if (!has(key)) return std::nullopt;
    used_.insert(key);
    base_keys_[key] = key;
    return checked_number(key, obj_->at(key), sign);
  }

  std::optional<bool> boolean(const std::string& key) {
    known_.push_back(key);
    if (!has(key)) return std::nullopt;
    used_.insert(key);
    const json& v = obj_->at(key);
    if (!v.is_boolean()) {
      error(key, "must be true or false, got " + v.dump());
      return std::nullopt;
    }
    return v.get<bool>();
  }

  std::optional<std::string> string(const std::string& key) {
    known_.push_back(key);
    if (!has(key)) return std::nullopt;
    used_.insert(key);
    const json& v = obj_->at(key);
    if (!v.is_string()) {
      error(key, "must be a string, got " + v.dump());
      return std::nullopt;
    }
    return v.get<std::string>();
  }

  const json* raw(const std::string& key) {
    known_.push_back(key);
    if (!has(key)) return nullptr;
    used_.insert(key);
    return &obj_->at(key);
  }

  std::optional<std::vector<double>> number_array(const std::string& key) {
    const json* v = raw(key);
    if (!v) return std::nullopt;
    return to_numbers(key, *v);
  }

  std::optional<std::vector<double>> to_numbers(const std::string& key, const json& v) {
    if (!v.is_array()) {
      error(key, "must be an array of numbers");
      return std::nullopt;
    }
    if (v.size() > max_history_samples) {
      error(key, "has " + std::to_string(v.size()) + " samples; a request takes at most " +
                     std::to_string(max_history_samples) + " (use output.history_stride to thin a history)");
      return std::nullopt;
    }
    std::vector<double> xs;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) {
        error(key, "sample " + std::to_string(i) + " is not a finite number: " + v[i].dump());
        return std::nullopt;
      }
      xs.push_back(v[i].get<double>());
    }
    return xs;
  }

  const json* object_json() const { return obj_; }

  /// base_<unit> or base: {"value", "unit"}, a number or an array of numbers; SI values.
  std::optional<std::vector<double>> quantity_values(const std::string& base, sc::Dimensions dims,
                                                     Sign sign = Sign::positive) {
    known_.push_back(base + "_<" + sc::dimension_name(dims) + " unit> (a number or an array)");
    bases_[base] = dims;
    const auto found = find_quantity(base, dims);
    if (!found) return std::nullopt;
    const auto& [key, value, unit] = *found;
    std::vector<double> out;
    if (value->is_array()) {
      if (value->empty()) error(key, "must not be empty");
      if (value->size() > max_quantity_values) {
        error(key, "has " + std::to_string(value->size()) + " values; a request takes at most " +
                       std::to_string(max_quantity_values) + " (the answer grows with each)");
        return std::nullopt;
      }
      for (std::size_t i = 0; i < value->size(); ++i) {
        const opt x = checked_number(key + "[" + std::to_string(i) + "]", (*value)[i], sign);
        if (!x) return std::nullopt;
        out.push_back(*x * unit->to_si);
      }
    } else {
      const opt x = checked_number(key, *value, sign);
      if (!x) return std::nullopt;
      out.push_back(*x * unit->to_si);
    }
    return out;
  }

  /// base_<unit> or base: {"value", "unit"}; the SI value.
  opt quantity(const std::string& base, sc::Dimensions dims, Sign sign = Sign::positive) {
    known_.push_back(base + "_<" + sc::dimension_name(dims) + " unit>");
    bases_[base] = dims;
    const auto found = find_quantity(base, dims);
    if (!found) return std::nullopt;
    const auto& [key, value, unit] = *found;
    const opt x = checked_number(key, *value, sign);
    if (!x) return std::nullopt;
    return *x * unit->to_si;
  }

 private:
  struct FoundQuantity {
    std::string key;  // the field (or "field.value") that holds the number
    const json* value;
    const sc::Unit* unit;
  };

  std::optional<FoundQuantity> find_quantity(const std::string& base, sc::Dimensions dims) {
    if (!obj_) return std::nullopt;
    std::vector<std::string> found;
    for (const auto& [k, v] : obj_->items()) {
      if (k == base)
        found.push_back(k);
      else if (const auto s = sc::split_unit_suffix(k); s && s->name == base)
        found.push_back(k);
    }
    if (found.empty()) return std::nullopt;
    for (const std::string& k : found) used_.insert(k);
    base_keys_[base] = found.front();
    if (found.size() > 1) {
      error(found[1], "gives " + base + " a second time (also " + field(found[0]) + ")");
      return std::nullopt;
    }
    const std::string& key = found.front();
    const json& v = obj_->at(key);
    const sc::Unit* unit = nullptr;
    FoundQuantity result{key, &v, nullptr};
    if (key == base) {
      if (!v.is_object()) {
        error(key, "needs a unit: write " + base + "_<unit> (" + sc::dimension_name(dims) +
                       " units: " + sc::units_of(dims) + ") or {\"value\": ..., \"unit\": ...}");
        return std::nullopt;
      }
      for (const auto& [k, inner] : v.items())
        if (k != "value" && k != "unit")
          error(key + "." + k, "unknown field (a quantity has 'value' and 'unit')");
      if (!v.contains("value")) error(key + ".value", "is required");
      if (!v.contains("unit") || !v.at("unit").is_string()) {
        error(key + ".unit", "is required: a unit name such as " + sc::units_of(dims));
        return std::nullopt;
      }
      unit = sc::find_unit(v.at("unit").get<std::string>());
      if (!unit) {
        error(key + ".unit", "unknown unit " + v.at("unit").dump() + "; " + sc::dimension_name(dims) +
                                 " units: " + sc::units_of(dims));
        return std::nullopt;
      }
      if (!v.contains("value")) return std::nullopt;
      result.key = key + ".value";
      result.value = &v.at("value");
    } else {
      unit = sc::split_unit_suffix(key)->unit;
    }
    if (!(unit->dims == dims)) {
      error(key, "has a unit of " + sc::dimension_name(unit->dims) + " (" + std::string(unit->symbol) +
                     "), but " + base + " is a " + sc::dimension_name(dims) + ": use one of " +
                     sc::units_of(dims));
      return std::nullopt;
    }
    result.unit = unit;
    return result;
  }

 public:
  /// Every key not read is an error: an unknown unit of a known quantity, or an unknown field.
  void finish() {
    if (!obj_) return;
    for (const auto& [k, v] : obj_->items()) {
      if (used_.count(k)) continue;
      std::string best;
      for (const auto& [base, dims] : bases_)
        if (k.size() > base.size() + 1 && k.compare(0, base.size() + 1, base + "_") == 0 &&
            base.size() > best.size())
          best = base;
      if (!best.empty()) {
        const sc::Dimensions dims = bases_.at(best);
        error(k, "unknown unit '" + k.substr(best.size() + 1) + "' for " + best + "; " +
                     sc::dimension_name(dims) + " units: " + sc::units_of(dims));
      } else {
        std::string names;
        for (const std::string& n : known_) names += (names.empty() ? "" : ", ") + n;
        error(k, "unknown field; known here: " + names);
      }
    }
  }

 private:
  opt checked_number(const std::string& key, const json& v, Sign sign) {
    if (!v.is_number()) {
      error(key, "must be a number, got " + v.dump());
      return std::nullopt;
    }
    const double x = v.get<double>();
    if (!std::isfinite(x)) {
      error(key, "must be finite");
      return std::nullopt;
    }
    if (sign == Sign::positive && !(x > 0.0)) {
      error(key, "must be > 0, got " + general_text(x, 10));
      return std::nullopt;
    }
    if (sign == Sign::nonnegative && x < 0.0) {
      error(key, "must be >= 0, got " + general_text(x, 10));
      return std::nullopt;
    }
    return x;
  }

  const json* obj_;
  std::string path_;
  Errors& errors_;
  std::set<std::string> used_;
  std::vector<std::string> known_;
  std::map<std::string, std::string> base_keys_;
  std::map<std::string, sc::Dimensions> bases_;
};

void throw_if(const Errors& errors) {
  if (!errors.empty()) throw InvalidInput(errors);
}

/// Runs a computation of the scaling library; its errors name base fields of `f`.
template <class F>
auto with_fields(const Fields& f, F&& compute) {
  try {
    return compute();
  } catch (const sc::ScalingInputError& e) {
    throw InvalidInput(f.key_of(e.field()), e.message());
  }
}

// ------------------------------------------------------------------------------------------------
// Output in both unit systems.
json in_units(double si, std::initializer_list<const char*> unit_keys) {
  json j = json::object();
  for (const char* k : unit_keys) j[k] = si / sc::find_unit(k)->to_si;
  return j;
}

void put_if(json& j, const char* key, opt si, std::initializer_list<const char*> units) {
  if (si) j[key] = in_units(*si, units);
}

json condition_json(const sc::FlightCondition& c) {
  json j;
  j["chord"] = in_units(2.0 * c.semichord_m, {"m", "ft", "in"});
  j["speed"] = in_units(c.speed_m_s, {"m_s", "ft_s", "kt"});
  j["density"] = in_units(c.density_kg_m3, {"kg_m3", "slug_ft3"});
  j["pitch_frequency"] = in_units(c.pitch_frequency_rad_s, {"hz", "rad_s"});
  j["ubar"] = c.ubar;
  j["time_per_tbar_s"] = 2.0 * sc::pi / c.pitch_frequency_rad_s;
  put_if(j, "span", c.span_m, {"m", "ft", "in"});
  put_if(j, "speed_of_sound", c.speed_of_sound_m_s, {"m_s", "ft_s"});
  put_if(j, "viscosity", c.viscosity_pa_s, {"pa_s", "slug_per_ft_s"});
  if (c.mach) j["mach"] = *c.mach;
  return j;
}

// ------------------------------------------------------------------------------------------------
// A wing description or a flight condition (a subset of it).
enum class WingKeys { condition, full };

sc::WingDescription read_wing(Fields& f, WingKeys keys) {
  sc::WingDescription w;
  const opt chord = f.quantity("chord", length_dims);
  const opt semichord = f.quantity("semichord", length_dims);
  if (chord && semichord) f.error(f.key_name("semichord"), "give chord or semichord, not both");
  w.semichord_m = chord ? opt(*chord / 2.0) : semichord;
  if (!chord && semichord) f.alias("chord", "semichord");
  w.span_m = f.quantity("span", length_dims);
  w.speed_m_s = f.quantity("speed", velocity_dims);
  w.mach = f.number("mach", Sign::positive);
  w.density_kg_m3 = f.quantity("density", density_dims);
  w.altitude_m = f.quantity("altitude", length_dims, Sign::any);
  w.temperature_offset_k = f.number("temperature_offset_k");
  f.alias("temperature_offset", "temperature_offset_k");
  w.speed_of_sound_m_s = f.quantity("speed_of_sound", velocity_dims);
  w.viscosity_pa_s = f.quantity("viscosity", viscosity_dims);
  w.pitch_frequency_rad_s = f.quantity("pitch_frequency", frequency_dims);
  w.ubar = f.number("ubar", Sign::positive);
  if (keys == WingKeys::condition) return w;

  w.reynolds = f.number("reynolds", Sign::positive);
  w.gamma = f.number("gamma", Sign::positive);
  if (w.gamma && !(*w.gamma > 1.0 && *w.gamma <= 5.0 / 3.0 + 1e-9))
    f.error("gamma", "must be in (1, 5/3], got " + general_text(*w.gamma, 10));
  w.mass_per_span_kg_m = f.quantity("mass_per_span", mass_per_span_dims);
  w.mass_ratio = f.number("mass_ratio", Sign::positive);
  w.static_moment_per_span_kg = f.quantity("static_moment_per_span", mass_dims, Sign::any);
  w.x_alpha = f.number("x_alpha");
  w.flap_static_moment_per_span_kg = f.quantity("flap_static_moment_per_span", mass_dims, Sign::any);
  w.x_beta = f.number("x_beta");
  w.pitch_inertia_per_span_kg_m = f.quantity("pitch_inertia_per_span", inertia_per_span_dims);
  w.r_alpha = f.number("r_alpha", Sign::positive);
  w.flap_inertia_per_span_kg_m = f.quantity("flap_inertia_per_span", inertia_per_span_dims);
  w.r_beta = f.number("r_beta", Sign::positive);
  w.a_h = f.number("a_h");
  w.c_beta = f.number("c_beta");
  if (w.c_beta && !(*w.c_beta > -1.0 && *w.c_beta < 1.0))
    f.error("c_beta",
            "must be inside the chord, in (-1, 1) semichords from midchord, got " + general_text(*w.c_beta, 10));
  w.plunge_frequency_rad_s = f.quantity("plunge_frequency", frequency_dims);
  w.plunge_stiffness_per_span_n_m2 = f.quantity("plunge_stiffness_per_span", pressure_dims);
  w.pitch_stiffness_per_span_n = f.quantity("pitch_stiffness_per_span", force_dims);
  w.flap_frequency_rad_s = f.quantity("flap_frequency", frequency_dims);
  w.flap_stiffness_per_span_n = f.quantity("flap_stiffness_per_span", force_dims);
  w.omega_h_over_omega_alpha = f.number("omega_h_over_omega_alpha", Sign::positive);
  w.omega_beta_over_omega_alpha = f.number("omega_beta_over_omega_alpha", Sign::positive);
  w.oscillation_frequency_rad_s = f.quantity("oscillation_frequency", frequency_dims);
  w.reduced_frequency = f.number("reduced_frequency", Sign::positive);
  w.plunge_amplitude_m = f.quantity("plunge_amplitude", length_dims, Sign::any);
  w.xi0 = f.number("xi0");
  w.pitch_amplitude_rad = f.quantity("pitch_amplitude", sc::dimensionless, Sign::any);
  w.flap_amplitude_rad = f.quantity("flap_amplitude", sc::dimensionless, Sign::any);
  w.pitch_phase_rad = f.quantity("pitch_phase", sc::dimensionless, Sign::any);
  w.flap_phase_rad = f.quantity("flap_phase", sc::dimensionless, Sign::any);
  return w;
}

// ------------------------------------------------------------------------------------------------
// Ratios given directly: n_L, n_M, n_T or length, velocity and density ratios.
struct RatioFields {
  opt n_L, n_M, n_T, length, velocity, density;
  bool any_primary() const { return n_L || n_M || n_T; }
  bool any_flow() const { return length || velocity || density; }
  bool any() const { return any_primary() || any_flow(); }
};

RatioFields read_ratio_fields(Fields& f) {
  RatioFields r;
  r.n_L = f.number("n_L", Sign::positive);
  r.n_M = f.number("n_M", Sign::positive);
  r.n_T = f.number("n_T", Sign::positive);
  r.length = f.number("length_ratio", Sign::positive);
  r.velocity = f.number("velocity_ratio", Sign::positive);
  r.density = f.number("density_ratio", Sign::positive);
  if (r.any_primary() && r.any_flow())
    f.error(r.length     ? "length_ratio"
            : r.velocity ? "velocity_ratio"
                         : "density_ratio",
            "give n_L, n_M, n_T or the length, velocity and density ratios, not both");
  if (r.any_primary())
    for (const auto& [name, x] : {std::pair{"n_L", r.n_L}, {"n_M", r.n_M}, {"n_T", r.n_T}})
      if (!x) f.error(name, "is required with the other primary ratios (n_L, n_M, n_T)");
  return r;
}

struct FlowRatios {
  double length, velocity, density;
};
FlowRatios flow_ratios_of(const sc::ScaleRatios& r) { return {r.n_L, r.velocity(), r.density()}; }

json primary_json(const sc::ScaleRatios& r) { return {{"n_L", r.n_L}, {"n_M", r.n_M}, {"n_T", r.n_T}}; }
json flow_json(const FlowRatios& r) {
  return {{"length_ratio", r.length}, {"velocity_ratio", r.velocity}, {"density_ratio", r.density}};
}

/// Each flow ratio from its field or from the two sides' conditions (both needed).
sc::ScaleRatios resolve_ratios(Fields& top, const RatioFields& rf, Fields* model_f,
                               const sc::WingDescription* model, Fields* full_f,
                               const sc::WingDescription* full) {
  if (rf.any_primary())
    return with_fields(top, [&] { return sc::make_scale_ratios(*rf.n_L, *rf.n_M, *rf.n_T); });
  Errors errors;
  auto side_value = [&](const char* what, const std::function<opt(const sc::WingDescription&, Fields&)>& get,
                        opt given, const char* field, const char* side_field) -> double {
    opt m = model ? get(*model, *model_f) : std::nullopt;
    opt w = full ? get(*full, *full_f) : std::nullopt;
    if (given && m && w) {
      errors.push_back({top.field(field), std::string("is given twice: by ") + field + " and by model." +
                                              side_field + " / full_scale." + side_field + "; give one"});
      return 1.0;
    }
    if (given) return *given;
    if (m && w) return *m / *w;
    errors.push_back(
        {top.field(field), std::string("is required (the ") + what + " ratio, model / full scale), or " +
                               side_field + " in both model and full_scale" +
                               (std::string(field) == "velocity_ratio"
                                    ? " (a Mach number is a speed only with speed_of_sound or an altitude)"
                                    : "")});
    return 1.0;
  };
  const double L = side_value(
      "length", [](const sc::WingDescription& w, Fields&) { return w.semichord_m; }, rf.length,
      "length_ratio", "chord");
  const double V = side_value(
      "velocity",
      [](const sc::WingDescription& w, Fields& f) {
        return with_fields(f, [&] { return sc::resolve_speed(w, std::nullopt); });
      },
      rf.velocity, "velocity_ratio", "speed");
  const double rho = side_value(
      "air density",
      [](const sc::WingDescription& w, Fields& f) {
        return with_fields(f, [&] { return sc::resolve_air(w).density_kg_m3; });
      },
      rf.density, "density_ratio", "density");
  throw_if(errors);
  return with_fields(top, [&] { return sc::make_scale_ratios_from_flow(L, V, rho); });
}

// ------------------------------------------------------------------------------------------------
// Presets: named requests.
struct Preset {
  std::string name;
  std::string operation;
  std::string description;
  std::function<json()> request;
};

json paper_example_request(double speed_factor) {
  json values = json::object();
  for (const sc::PaperExampleInput& v : sc::paper_example_model_values())
    values[std::string(v.name)] = v.model_value;
  return {{"length_ratio", sc::paper_example_length_ratio},
          {"velocity_ratio", 1.0 / speed_factor},
          {"density_ratio", 1.0},
          {"model_values", values}};
}

/// The paper's 64A006 case at full scale: sea level, a_inf = 1100 ft/s, c = 10 ft, M = 0.85, Ubar = 3.
json paper_full_scale() {
  return {
      {"chord_ft", 10.0}, {"mach", 0.85}, {"speed_of_sound_ft_s", 1100.0}, {"density_slug_ft3", 0.0023769}};
}

json paper_actuator_request(double beta_max_deg, double sample_period_tau) {
  // The paper's actuator rate: 1 deg per (c sqrt(gamma) / a_inf), in deg/s at full scale.
  const double rate_deg_s = 1.0 * 1100.0 / (10.0 * std::sqrt(1.4));
  return {{"ubar", 3.0},
          {"full_scale", paper_full_scale()},
          {"beta_max_deg", beta_max_deg},
          {"sample_period_tau", sample_period_tau},
          {"actuator_rate_deg_s", rate_deg_s}};
}

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list = {
      {"paper_example", "ratios",
       "The paper's worked example (piezoelectric wing of Refs. 36-37): L_m/L_w = 1/6, V_w = V_m, same air "
       "density; model 12.4 Hz pitch, 2.4 Hz plunge, flutter 6.1 Hz, 11.4 lb, chord 15.6 in, span 48 in",
       [] { return paper_example_request(1.0); }},
      {"paper_example_double_speed", "ratios", "The paper's worked example with V_w = 2 V_m",
       [] { return paper_example_request(2.0); }},
      {"paper_power_conversion", "convert",
       "The paper's hinge moment and power scales for the 64A006 case: sea level (rho = 0.0023769 "
       "slug/ft^3), "
       "a_inf = 1100 ft/s, c = 10 ft, M = 0.85, Ubar = 3; per unit Ch and unit Ch d(beta)/d(tbar)",
       [] {
         return json{
             {"ubar", 3.0}, {"full_scale", paper_full_scale()}, {"ch", 1.0}, {"power_coefficient", 1.0}};
       }},
      {"paper_fig3_actuator", "actuator",
       "The paper's Fig. 3 actuator: 93 deg/s, beta_max = 4 deg, T_e = 0.4 pi / omega_alpha (failed)",
       [] { return paper_actuator_request(4.0, 0.4 * sc::pi); }},
      {"paper_fig4_actuator", "actuator",
       "The paper's Fig. 4 actuator: 93 deg/s, beta_max = 2 deg, T_e = 0.4 pi / omega_alpha (suppressed)",
       [] { return paper_actuator_request(2.0, 0.4 * sc::pi); }},
      {"paper_fig5_actuator", "actuator",
       "The paper's Fig. 5 actuator: 93 deg/s, beta_max = 4 deg, T_e = 0.8 pi / omega_alpha (suppressed)",
       [] { return paper_actuator_request(4.0, 0.8 * sc::pi); }},
  };
  return list;
}

/// Expands {"preset": NAME, ...}: the preset's request with the remaining fields merged over it.
json expand_preset(std::string_view operation, const json& request, std::string* preset_name) {
  if (!request.is_object() || !request.contains("preset")) return request;
  const json& name = request.at("preset");
  std::string names;
  for (const Preset& p : presets()) names += (names.empty() ? "" : ", ") + p.name + " (" + p.operation + ")";
  if (!name.is_string()) throw InvalidInput("preset", "must be a preset name; known: " + names);
  for (const Preset& p : presets()) {
    if (p.name != name.get<std::string>()) continue;
    if (p.operation != operation)
      throw InvalidInput("preset", "preset '" + p.name + "' is a request for the '" + p.operation +
                                       "' operation, not '" + std::string(operation) + "'");
    json doc = p.request();
    json patch = request;
    patch.erase("preset");
    doc.merge_patch(patch);
    *preset_name = p.name;
    return doc;
  }
  throw InvalidInput("preset", "unknown preset " + name.dump() + "; known: " + names);
}

// ------------------------------------------------------------------------------------------------
// Operation: ratios.

/// {name_unit: value} scaled by the dimension of each unit.
json scale_values(Fields& values, const sc::ScaleRatios& r, bool to_full_scale) {
  json out = json::object();
  if (!values.present()) return out;
  std::vector<std::string> keys;
  for (const auto& [k, v] : values.object_json()->items()) keys.push_back(k);
  for (const std::string& key : keys) {
    const json* v = values.raw(key);
    const auto split = sc::split_unit_suffix(key);
    if (!split) {
      values.error(key,
                   "needs its unit as the tail of its name (e.g. pitch_frequency_hz, weight_lb, chord_in); "
                   "units: " +
                       sc::units_of(length_dims) + ", " + sc::units_of(frequency_dims) + ", ...");
      continue;
    }
    if (!v->is_number() || !std::isfinite(v->get<double>())) {
      values.error(key, "must be a finite number, got " + v->dump());
      continue;
    }
    const double x = v->get<double>();
    out[key] =
        to_full_scale ? sc::to_full_scale(x, split->unit->dims, r) : sc::to_model(x, split->unit->dims, r);
  }
  return out;
}

/// What is known of one side's flight condition, for the answer.
json partial_condition_json(const sc::WingDescription& w, Fields& f) {
  json j = json::object();
  if (w.semichord_m) j["chord"] = in_units(2.0 * *w.semichord_m, {"m", "ft", "in"});
  if (w.span_m) j["span"] = in_units(*w.span_m, {"m", "ft", "in"});
  const opt V = with_fields(f, [&] { return sc::resolve_speed(w, std::nullopt); });
  const sc::AirProperties air = with_fields(f, [&] { return sc::resolve_air(w); });
  if (V) j["speed"] = in_units(*V, {"m_s", "ft_s", "kt"});
  if (air.density_kg_m3) j["density"] = in_units(*air.density_kg_m3, {"kg_m3", "slug_ft3"});
  if (air.speed_of_sound_m_s) j["speed_of_sound"] = in_units(*air.speed_of_sound_m_s, {"m_s", "ft_s"});
  if (air.viscosity_pa_s) j["viscosity"] = in_units(*air.viscosity_pa_s, {"pa_s", "slug_per_ft_s"});
  if (V && air.speed_of_sound_m_s) j["mach"] = *V / *air.speed_of_sound_m_s;
  if (V && w.semichord_m && air.density_kg_m3 && air.viscosity_pa_s)
    j["reynolds"] = *air.density_kg_m3 * *V * 2.0 * *w.semichord_m / *air.viscosity_pa_s;
  const opt omega = with_fields(f, [&] { return sc::resolve_pitch_frequency(w); });
  if (omega) j["pitch_frequency"] = in_units(*omega, {"hz", "rad_s"});
  if (w.ubar)
    j["ubar"] = *w.ubar;
  else if (V && omega && w.semichord_m)
    j["ubar"] = *V / (*w.semichord_m * *omega);
  return j;
}

json ratios_notes(const sc::ScaleRatios& r) {
  json notes = json::array();
  notes.push_back(
      "each ratio is model / full scale, n_M^a n_L^b n_T^c for a quantity of dimension M^a L^b T^c "
      "(Eq. 31); full_scale_over_model is its inverse");
  notes.push_back(
      "the ratios carry a model's measurements to full scale only if the model is aeroelastically "
      "similar: Ubar, mu, the frequency ratios and the other groups matched (operation 'similarity')");
  std::ostringstream s;
  s << "full-scale mass = " << 1.0 / r.n_M << " x model mass, with air density ratio " << r.density()
    << " (M = rho L^3)";
  notes.push_back(s.str());
  const double froude = r.velocity() * r.velocity() / r.n_L;  // (V^2 / g L) ratio, g not scaled
  if (std::abs(froude - 1.0) > 1e-6) {
    std::ostringstream f;
    f << "the Froude number V^2 / (g L) is not matched (ratio " << froude
      << "): weights scale as masses here (g is not scaled), so static deflections under gravity do not "
         "scale like the air loads";
    notes.push_back(f.str());
  }
  return notes;
}

json paper_comparison(const sc::ScaleRatios& r, const json& full_scale_values) {
  json out = json::array();
  if (std::abs(r.n_L - sc::paper_example_length_ratio) > 1e-12 || std::abs(r.density() - 1.0) > 1e-12)
    return out;
  const double speed_factor = 1.0 / r.velocity();  // V_w / V_m
  for (const sc::PaperPrinted& p : sc::paper_example_printed_values()) {
    if (std::abs(p.full_scale_over_model_speed - speed_factor) > 1e-9) continue;
    const std::string name(p.name);
    if (!full_scale_values.contains(name)) continue;
    const double computed = full_scale_values.at(name).get<double>();
    out.push_back({{"name", name},
                   {"computed", computed},
                   {"paper", p.printed},
                   {"difference", computed - p.printed},
                   {"note", std::string(p.note)}});
  }
  out.push_back(
      {{"name", "mass_ratio_full_over_model"},
       {"computed", 1.0 / r.n_M},
       {"paper", 216.0},
       {"difference", 1.0 / r.n_M - 216.0},
       {"note", "M_w = (L_w / L_m)^3 M_m with the same air density (the paper writes L_n for L_m)"}});
  return out;
}

json op_ratios(const json& req, const std::string& preset) {
  Errors errors;
  Fields top(&req, "", errors);
  const RatioFields rf = read_ratio_fields(top);
  Fields model_f(top.raw("model"), "model", errors);
  Fields full_f(top.raw("full_scale"), "full_scale", errors);
  sc::WingDescription model, full;
  if (model_f.present()) model = read_wing(model_f, WingKeys::condition);
  if (full_f.present()) full = read_wing(full_f, WingKeys::condition);
  Fields model_values(top.raw("model_values"), "model_values", errors);
  Fields full_values(top.raw("full_scale_values"), "full_scale_values", errors);
  top.finish();
  model_f.finish();
  full_f.finish();
  throw_if(errors);

  const sc::ScaleRatios r =
      resolve_ratios(top, rf, model_f.present() ? &model_f : nullptr, model_f.present() ? &model : nullptr,
                     full_f.present() ? &full_f : nullptr, full_f.present() ? &full : nullptr);
  const json to_full = scale_values(model_values, r, true);
  const json to_model = scale_values(full_values, r, false);
  throw_if(errors);

  json ratios = json::object(), inverse = json::object(), quantities = json::array();
  for (const sc::DerivedRatio& d : sc::compute_derived_ratios(r)) {
    const std::string name(d.quantity->name);
    ratios[name] = d.model_over_full_scale;
    inverse[name] = 1.0 / d.model_over_full_scale;
    quantities.push_back(
        {{"name", name},
         {"dimension",
          {{"M", d.quantity->dims.mass}, {"L", d.quantity->dims.length}, {"T", d.quantity->dims.time}}},
         {"description", std::string(d.quantity->description)},
         {"model_over_full_scale", d.model_over_full_scale}});
  }
  json answer = {{"operation", "ratios"},
                 {"primary", primary_json(r)},
                 {"flow_ratios", flow_json(flow_ratios_of(r))},
                 {"ratios", ratios},
                 {"full_scale_over_model", inverse},
                 {"quantities", quantities},
                 {"notes", ratios_notes(r)}};
  if (model_values.present()) answer["full_scale_values"] = to_full;
  if (full_values.present()) answer["model_values"] = to_model;
  if (model_f.present() || full_f.present()) {
    json c = json::object();
    if (model_f.present()) c["model"] = partial_condition_json(model, model_f);
    if (full_f.present()) c["full_scale"] = partial_condition_json(full, full_f);
    answer["conditions"] = c;
  }
  if (!preset.empty()) {
    answer["preset"] = preset;
    if (preset.starts_with("paper_example")) answer["paper_comparison"] = paper_comparison(r, to_full);
  }
  return answer;
}

// ------------------------------------------------------------------------------------------------
// Operations: groups and similarity.

json group_json(const sc::SimilarityGroup& g) {
  json j = {{"name", std::string(g.name)},
            {"symbol", std::string(g.symbol)},
            {"definition", std::string(g.definition)},
            {"kind", std::string(sc::to_string(g.kind))},
            {"value", number_or_null(g.value)}};
  if (!g.value) j["missing"] = g.missing;
  return j;
}

json groups_notes(const sc::WingDescription& w) {
  json notes = json::array();
  notes.push_back(
      "the 16 incompressible groups of the paper (after Eq. 30), Mach and gamma for compressible flow, "
      "then Ubar and the Reynolds number (chord-based); angles in degrees");
  if (!w.gamma) notes.push_back("gamma not given: 1.4 (air)");
  notes.push_back(
      "for the flutter (stability) problem the motion groups (xi0, k, omega_alpha/omega, amplitudes and "
      "phases) are results, not inputs; matching Ubar then fixes the reduced frequency");
  return notes;
}

json op_groups(const json& req) {
  Errors errors;
  Fields top(&req, "", errors);
  Fields wing_f(top.raw("wing"), "wing", errors);
  if (!wing_f.present() && errors.empty()) errors.push_back({"wing", "is required: the wing description"});
  sc::WingDescription w;
  if (wing_f.present()) w = read_wing(wing_f, WingKeys::full);
  top.finish();
  wing_f.finish();
  throw_if(errors);
  const std::vector<sc::SimilarityGroup> groups =
      with_fields(wing_f, [&] { return sc::compute_similarity_groups(w); });
  json list = json::array(), values = json::object(), missing = json::array();
  for (const sc::SimilarityGroup& g : groups) {
    list.push_back(group_json(g));
    values[std::string(g.name)] = number_or_null(g.value);
    if (!g.value) missing.push_back(std::string(g.name));
  }
  return {{"operation", "groups"},
          {"groups", list},
          {"values", values},
          {"not_computed", missing},
          {"conditions", partial_condition_json(w, wing_f)},
          {"notes", groups_notes(w)}};
}

json op_similarity(const json& req) {
  Errors errors;
  Fields top(&req, "", errors);
  Fields model_f(top.raw("model"), "model", errors);
  Fields full_f(top.raw("full_scale"), "full_scale", errors);
  if (!model_f.present() && !top.has("model"))
    errors.push_back({"model", "is required: the model's wing description"});
  if (!full_f.present() && !top.has("full_scale"))
    errors.push_back({"full_scale", "is required: the full-scale wing description"});
  sc::SimilarityOptions o;
  o.relative_tolerance = top.number("relative_tolerance", Sign::positive).value_or(o.relative_tolerance);
  o.location_tolerance = top.number("location_tolerance", Sign::positive).value_or(o.location_tolerance);
  o.angle_tolerance_deg = top.number("angle_tolerance_deg", Sign::positive).value_or(o.angle_tolerance_deg);
  sc::WingDescription model, full;
  if (model_f.present()) model = read_wing(model_f, WingKeys::full);
  if (full_f.present()) full = read_wing(full_f, WingKeys::full);
  top.finish();
  model_f.finish();
  full_f.finish();
  throw_if(errors);

  sc::SimilarityReport rep;
  try {
    rep = sc::check_similarity(model, full, o);
  } catch (const sc::ScalingInputError& e) {
    const std::string& f = e.field();
    if (f.starts_with("model.")) throw InvalidInput(model_f.key_of(f.substr(6)), e.message());
    if (f.starts_with("full_scale.")) throw InvalidInput(full_f.key_of(f.substr(11)), e.message());
    throw InvalidInput(top.key_of(f), e.message());
  }
  json groups = json::array(), mismatches = json::array();
  for (const sc::GroupComparison& c : rep.groups) {
    json g = {{"name", std::string(c.model.name)},
              {"symbol", std::string(c.model.symbol)},
              {"kind", std::string(sc::to_string(c.model.kind))},
              {"model", number_or_null(c.model.value)},
              {"full_scale", number_or_null(c.full_scale.value)},
              {"compared", c.compared},
              {"matched", c.matched},
              {"difference", number_or_null(c.difference)},
              {"relative_difference", number_or_null(c.relative_difference)}};
    if (!c.compared) {
      json need = json::object();
      if (!c.model.value) need["model"] = c.model.missing;
      if (!c.full_scale.value) need["full_scale"] = c.full_scale.missing;
      g["missing"] = need;
    }
    if (c.compared && !c.matched) {
      g["consequence"] = c.consequence;
      mismatches.push_back({{"name", std::string(c.model.name)},
                            {"symbol", std::string(c.model.symbol)},
                            {"model", *c.model.value},
                            {"full_scale", *c.full_scale.value},
                            {"difference", *c.difference},
                            {"relative_difference", number_or_null(c.relative_difference)},
                            {"consequence", c.consequence}});
    }
    groups.push_back(g);
  }
  const sc::MachReynolds& mr = rep.mach_reynolds;
  json answer = {
      {"operation", "similarity"},
      {"similar", rep.similar},
      {"mismatches", mismatches},
      {"groups", groups},
      {"not_compared", rep.not_compared},
      {"mach_reynolds",
       {{"kept", mr.kept},
        {"mach_model", number_or_null(mr.mach_model)},
        {"mach_full_scale", number_or_null(mr.mach_full_scale)},
        {"reynolds_model", number_or_null(mr.reynolds_model)},
        {"reynolds_full_scale", number_or_null(mr.reynolds_full_scale)},
        {"reynolds_ratio", number_or_null(mr.reynolds_ratio)},
        {"model_density_factor_for_reynolds", number_or_null(mr.model_density_factor_for_reynolds)},
        {"message", mr.message}}},
      {"tolerances",
       {{"relative_tolerance", o.relative_tolerance},
        {"location_tolerance", o.location_tolerance},
        {"angle_tolerance_deg", o.angle_tolerance_deg}}}};
  // The scale ratios, when both sides give chord, speed and density.
  const opt Vm = sc::resolve_speed(model, std::nullopt), Vw = sc::resolve_speed(full, std::nullopt);
  const opt rm = sc::resolve_air(model).density_kg_m3, rw = sc::resolve_air(full).density_kg_m3;
  if (model.semichord_m && full.semichord_m && Vm && Vw && rm && rw) {
    const sc::ScaleRatios r =
        sc::make_scale_ratios_from_flow(*model.semichord_m / *full.semichord_m, *Vm / *Vw, *rm / *rw);
    answer["primary"] = primary_json(r);
    answer["flow_ratios"] = flow_json(flow_ratios_of(r));
  }
  if (!rep.similar)
    answer["summary"] = std::to_string(rep.mismatched.size()) +
                        " group(s) do not match: the model is not "
                        "aeroelastically similar to the full-scale wing";
  else
    answer["summary"] = "every compared group matches within the tolerances";
  return answer;
}

// ------------------------------------------------------------------------------------------------
// The two sides of convert and actuator: each given, or one given and the other by the ratios.
struct Sides {
  std::optional<sc::FlightCondition> model, full_scale;
  std::optional<sc::ScaleRatios> ratios;
  json notes = json::array();
};

Sides resolve_sides(Fields& top, const RatioFields& rf, Fields& model_f, const sc::WingDescription& model,
                    Fields& full_f, const sc::WingDescription& full, opt ubar) {
  Sides s;
  // A Ubar given at the top level is the top level's field, not the side's.
  auto resolve = [&](Fields& f, const sc::WingDescription& w) {
    try {
      return sc::resolve_flight_condition(w, ubar);
    } catch (const sc::ScalingInputError& e) {
      if (e.field() == "ubar" && ubar && !f.has("ubar")) throw InvalidInput(top.key_of("ubar"), e.message());
      throw InvalidInput(f.key_of(e.field()), e.message());
    }
  };
  for (Fields* f : {&model_f, &full_f})
    if (ubar && f->has("ubar"))
      throw InvalidInput(f->field("ubar"), "give ubar at the top level or per side, not both");
  if (model_f.present()) s.model = resolve(model_f, model);
  if (full_f.present()) s.full_scale = resolve(full_f, full);
  if (!s.model && !s.full_scale)
    throw InvalidInput("full_scale", "is required (or model): the flight condition");
  if (s.model && s.full_scale) {
    if (rf.any())
      throw InvalidInput(top.key_of(rf.length     ? "length_ratio"
                                    : rf.velocity ? "velocity_ratio"
                                    : rf.density  ? "density_ratio"
                                    : rf.n_L      ? "n_L"
                                    : rf.n_M      ? "n_M"
                                                  : "n_T"),
                         "give the model's flight condition or the ratios, not both");
    s.ratios = sc::make_scale_ratios_from_flow(s.model->semichord_m / s.full_scale->semichord_m,
                                               s.model->speed_m_s / s.full_scale->speed_m_s,
                                               s.model->density_kg_m3 / s.full_scale->density_kg_m3);
    if (std::abs(s.model->ubar / s.full_scale->ubar - 1.0) > 1e-3) {
      std::ostringstream n;
      n << "the model's Ubar (" << s.model->ubar << ") differs from full scale's (" << s.full_scale->ubar
        << "): the two are not similar, and one nondimensional result applies to only one of them";
      s.notes.push_back(n.str());
    }
    return s;
  }
  if (!rf.any()) return s;  // one side only
  if (rf.any_flow())
    for (const auto& [name, x] : {std::pair{"length_ratio", rf.length},
                                  {"velocity_ratio", rf.velocity},
                                  {"density_ratio", rf.density}})
      if (!x) throw InvalidInput(top.key_of(name), "is required to carry one side to the other");
  s.ratios = with_fields(top, [&] {
    return rf.any_primary() ? sc::make_scale_ratios(*rf.n_L, *rf.n_M, *rf.n_T)
                            : sc::make_scale_ratios_from_flow(*rf.length, *rf.velocity, *rf.density);
  });
  const FlowRatios f = flow_ratios_of(*s.ratios);
  if (s.full_scale)
    s.model = sc::scale_to_model(*s.full_scale, f.length, f.velocity, f.density);
  else
    s.full_scale = sc::scale_to_model(*s.model, 1.0 / f.length, 1.0 / f.velocity, 1.0 / f.density);
  s.notes.push_back(
      "one side from the other by the ratios; Ubar is the same, the other side's speed of sound and "
      "viscosity are unknown (no Mach or Reynolds number for it)");
  return s;
}

json scales_json(const sc::DimensionalScales& d) {
  return {{"hinge_moment_per_unit_ch", in_units(d.hinge_moment_per_span_n, {"n_m_per_m", "lbf_ft_per_ft"})},
          {"power_per_unit_power_coefficient",
           in_units(d.power_per_span_w_m, {"w_per_m", "hp_per_ft", "ft_lbf_s_per_ft"})},
          {"flap_rate_per_deg_per_tbar", in_units(d.rad_s_per_rad_per_tbar * sc::degree_rad, {"deg_s"})},
          {"time_per_tbar_s", d.time_per_tbar_s}};
}

/// Per span, and total when the span is known.
void put_hinge_moment(json& j, const char* key, double per_span_n, opt span_m) {
  json h = in_units(per_span_n, {"n_m_per_m", "lbf_ft_per_ft"});
  if (span_m) {
    h["n_m"] = per_span_n * *span_m;
    h["lbf_ft"] = per_span_n * *span_m / sc::find_unit("lbf_ft")->to_si;
  }
  j[key] = h;
}
void put_power(json& j, const char* key, double per_span_w_m, opt span_m) {
  json p = in_units(per_span_w_m, {"w_per_m", "hp_per_ft"});
  if (span_m) {
    p["w"] = per_span_w_m * *span_m;
    p["hp"] = per_span_w_m * *span_m / sc::horsepower_w;
  }
  j[key] = p;
}

// ------------------------------------------------------------------------------------------------
// Operation: convert (Eqs. 32-34).

struct History {
  std::optional<std::vector<double>> tbar, ch, beta_deg, power_coefficient;
};

/// A result's history (docs/design.md 5 columns); the columns not used here are accepted and ignored.
History read_history(Fields& h) {
  History out;
  if (!h.present()) return out;
  out.tbar = h.number_array("tbar");
  out.ch = h.number_array("ch");
  out.beta_deg = h.number_array("beta_deg");
  out.power_coefficient = h.number_array("power_coefficient");
  for (const char* ignored : {"xi", "alpha_deg", "beta_cmd_deg", "cl", "cm", "sensor"}) h.raw(ignored);
  if (!out.tbar) h.error("tbar", "is required in a history");
  for (const auto& [name, col] :
       {std::pair{"ch", &out.ch}, {"beta_deg", &out.beta_deg}, {"power_coefficient", &out.power_coefficient}})
    if (*col && out.tbar && (*col)->size() != out.tbar->size())
      h.error(name, "has " + std::to_string((*col)->size()) + " samples, tbar has " +
                        std::to_string(out.tbar->size()));
  return out;
}

json side_conversion(const sc::FlightCondition& c, opt ch, opt pc, opt average_pc, opt average_positive_pc,
                     const History& hist) {
  const sc::DimensionalScales d = sc::compute_dimensional_scales(c);
  json j = {{"conditions", condition_json(c)}, {"scales", scales_json(d)}};
  if (ch) put_hinge_moment(j, "hinge_moment", *ch * d.hinge_moment_per_span_n, c.span_m);
  if (pc) put_power(j, "power", *pc * d.power_per_span_w_m, c.span_m);
  if (average_pc) put_power(j, "average_power", *average_pc * d.power_per_span_w_m, c.span_m);
  if (average_positive_pc)
    put_power(j, "average_positive_power", *average_positive_pc * d.power_per_span_w_m, c.span_m);
  if (hist.tbar && (hist.ch || hist.power_coefficient)) {
    json h = json::object();
    h["tbar"] = *hist.tbar;
    std::vector<double> t;
    for (double x : *hist.tbar) t.push_back(x * d.time_per_tbar_s);
    h["t_s"] = t;
    auto column = [](const std::vector<double>& xs, double f) {
      std::vector<double> out;
      for (double x : xs) out.push_back(x * f);
      return out;
    };
    if (hist.ch) {
      h["hinge_moment_n_m_per_m"] = column(*hist.ch, d.hinge_moment_per_span_n);
      h["hinge_moment_lbf_ft_per_ft"] = column(*hist.ch, d.hinge_moment_per_span_n / sc::pound_force_n);
    }
    if (hist.power_coefficient) {
      h["power_w_per_m"] = column(*hist.power_coefficient, d.power_per_span_w_m);
      h["power_hp_per_ft"] =
          column(*hist.power_coefficient, d.power_per_span_w_m / sc::find_unit("hp_per_ft")->to_si);
    }
    j["history"] = h;
  }
  return j;
}

json op_convert(const json& req) {
  Errors errors;
  Fields top(&req, "", errors);
  const RatioFields rf = read_ratio_fields(top);
  const opt ubar = top.number("ubar", Sign::positive);
  const opt mu = top.number("mass_ratio", Sign::positive);
  const opt ch = top.number("ch");
  const opt pc = top.number("power_coefficient");
  const opt avg = top.number("average_power_coefficient");
  const opt t1 = top.number("tbar_1");
  const opt t2 = top.number("tbar_2");
  Fields model_f(top.raw("model"), "model", errors);
  Fields full_f(top.raw("full_scale"), "full_scale", errors);
  Fields hist_f(top.raw("history"), "history", errors);
  sc::WingDescription model, full;
  if (model_f.present()) model = read_wing(model_f, WingKeys::condition);
  if (full_f.present()) full = read_wing(full_f, WingKeys::condition);
  const History hist = read_history(hist_f);
  if (!ch && !pc && !avg && !hist_f.present())
    errors.push_back(
        {"ch", "give something to convert: ch, power_coefficient, average_power_coefficient or a history"});
  if (avg && hist.power_coefficient)
    errors.push_back({"average_power_coefficient", "give it or a history with power_coefficient, not both"});
  if ((t1 || t2) && !hist.power_coefficient)
    errors.push_back(
        {t1 ? "tbar_1" : "tbar_2", "averages a history: give history.tbar and history.power_coefficient"});
  top.finish();
  model_f.finish();
  full_f.finish();
  hist_f.finish();
  throw_if(errors);

  const Sides sides = resolve_sides(top, rf, model_f, model, full_f, full, ubar);
  opt average = avg, average_positive;
  double a = 0.0, b = 0.0;
  if (hist.power_coefficient) {
    a = t1.value_or(hist.tbar->front());
    b = t2.value_or(hist.tbar->back());
    auto avg_of = [&](bool positive) {
      try {
        return sc::average_power_coefficient(*hist.tbar, *hist.power_coefficient, a, b, positive);
      } catch (const sc::ScalingInputError& e) {
        const std::string& f = e.field();
        throw InvalidInput(f == "tbar_1" || f == "tbar_2" ? f : "history." + f, e.message());
      }
    };
    average = avg_of(false);
    average_positive = avg_of(true);
  }
  json answer = {{"operation", "convert"}};
  json nondim = {{"ch", number_or_null(ch)},
                 {"power_coefficient", number_or_null(pc)},
                 {"average_power_coefficient", number_or_null(average)}};
  if (average_positive) nondim["average_positive_power_coefficient"] = *average_positive;
  if (hist.power_coefficient) nondim["average_interval_tbar"] = {a, b};
  answer["input"] = nondim;
  if (sides.full_scale)
    answer["full_scale"] = side_conversion(*sides.full_scale, ch, pc, average, average_positive, hist);
  if (sides.model) answer["model"] = side_conversion(*sides.model, ch, pc, average, average_positive, hist);
  answer["ubar"] = sides.full_scale ? sides.full_scale->ubar : sides.model->ubar;
  if (sides.ratios) {
    const sc::ScaleRatios& r = *sides.ratios;
    answer["primary"] = primary_json(r);
    answer["flow_ratios"] = flow_json(flow_ratios_of(r));
    json ratios = json::object();
    for (const char* q :
         {"hinge_moment_per_span", "hinge_moment", "power_per_span", "power", "time", "frequency"})
      for (const sc::ScaledQuantity& s : sc::scaled_quantities())
        if (s.name == q) ratios[q] = r.ratio(s.dims);
    answer["ratios"] = ratios;
  }
  if (mu) {
    const double u = sides.full_scale ? sides.full_scale->ubar : sides.model->ubar;
    const sc::NondimensionalScales n = sc::compute_nondimensional_scales(u, *mu);
    json nd = {
        {"mass_ratio", *mu},
        {"hinge_moment_bar_per_unit_ch", n.hinge_moment_bar_per_ch},
        {"power_bar_per_unit_power_coefficient", n.power_bar_per_power_coefficient},
        {"note", "Eqs. (32)-(34) with omega = omega_alpha: the same for the model and the full-scale wing"}};
    if (ch) nd["hinge_moment_bar"] = *ch * n.hinge_moment_bar_per_ch;
    if (pc) nd["power_bar"] = *pc * n.power_bar_per_power_coefficient;
    if (average) nd["average_power_bar"] = *average * n.power_bar_per_power_coefficient;
    answer["nondimensional"] = nd;
  }
  json notes = sides.notes;
  notes.push_back(
      "H = 2 rho V^2 b^2 Ch per span (Eq. 32); P = H d(beta)/dt = 2 rho V^2 b^2 (omega_alpha / 2 pi) "
      "Ch d(beta)/d(tbar) per span, beta in rad (Eq. 33); the average over [tbar_1, tbar_2] (Eq. 34)");
  answer["notes"] = notes;
  return answer;
}

// ------------------------------------------------------------------------------------------------
// Operation: actuator.

json requirement_json(const sc::ActuatorRequirement& r) {
  json j = {{"conditions", condition_json(r.condition)},
            {"scales", scales_json(sc::compute_dimensional_scales(r.condition))}};
  if (r.hinge_moment_per_span_n)
    put_hinge_moment(j, "hinge_moment", *r.hinge_moment_per_span_n, r.condition.span_m);
  if (r.flap_rate_rad_s) j["flap_rate"] = in_units(*r.flap_rate_rad_s, {"deg_s", "rad_s"});
  if (r.power_per_span_w_m) put_power(j, "power", *r.power_per_span_w_m, r.condition.span_m);
  if (r.average_power_per_span_w_m)
    put_power(j, "average_power", *r.average_power_per_span_w_m, r.condition.span_m);
  if (r.sample_period_s) j["sample_period_s"] = *r.sample_period_s;
  if (r.required_tracking_rate_rad_s)
    j["required_tracking_rate"] = in_units(*r.required_tracking_rate_rad_s, {"deg_s", "rad_s"});
  if (r.available_rate_rad_s) j["available_rate"] = in_units(*r.available_rate_rad_s, {"deg_s", "rad_s"});
  return j;
}

json op_actuator(const json& req) {
  Errors errors;
  Fields top(&req, "", errors);
  const RatioFields rf = read_ratio_fields(top);
  const opt ubar = top.number("ubar", Sign::positive);
  const opt flutter_ubar = top.number("flutter_ubar", Sign::positive);
  const opt margin = top.number("margin_above_flutter", Sign::nonnegative);
  sc::ActuatorDemand given;
  given.peak_ch = top.number("peak_ch", Sign::nonnegative);
  given.peak_flap_rate_deg_per_tbar = top.number("peak_flap_rate_deg_per_tbar", Sign::nonnegative);
  given.peak_power_coefficient = top.number("peak_power_coefficient", Sign::nonnegative);
  given.average_power_coefficient = top.number("average_power_coefficient");
  const opt safety = top.number("safety_factor", Sign::positive);
  const opt beta_max = top.number("beta_max_deg", Sign::positive);
  const opt travel = top.number("flap_travel_per_sample_deg", Sign::positive);
  const opt te_tau = top.number("sample_period_tau", Sign::positive);
  const opt te_tbar = top.number("sample_period_tbar", Sign::positive);
  const opt te_s = top.number("sample_period_s", Sign::positive);
  const opt rate_tbar = top.number("actuator_rate_deg_per_tbar", Sign::positive);
  const opt rate_s = top.number("actuator_rate_deg_s", Sign::positive);
  Fields model_f(top.raw("model"), "model", errors);
  Fields full_f(top.raw("full_scale"), "full_scale", errors);
  Fields hist_f(top.raw("history"), "history", errors);
  sc::WingDescription model, full;
  if (model_f.present()) model = read_wing(model_f, WingKeys::condition);
  if (full_f.present()) full = read_wing(full_f, WingKeys::condition);
  const History hist = read_history(hist_f);
  if (ubar && flutter_ubar)
    errors.push_back({"flutter_ubar", "give ubar or flutter_ubar with margin_above_flutter, not both"});
  if (margin && !flutter_ubar) errors.push_back({"margin_above_flutter", "needs flutter_ubar"});
  if (beta_max && travel)
    errors.push_back({"flap_travel_per_sample_deg", "give it or beta_max_deg, not both"});
  if ((te_tau ? 1 : 0) + (te_tbar ? 1 : 0) + (te_s ? 1 : 0) > 1)
    errors.push_back(
        {te_tbar ? "sample_period_tbar" : "sample_period_s", "give one of sample_period_tau, _tbar, _s"});
  if (rate_tbar && rate_s)
    errors.push_back({"actuator_rate_deg_s", "give it or actuator_rate_deg_per_tbar, not both"});
  const bool have_travel = beta_max || travel, have_period = te_tau || te_tbar || te_s;
  if (have_travel && !have_period)
    errors.push_back({"sample_period_tau", "is required for the tracking check (or _tbar, _s)"});
  if (have_period && !have_travel)
    errors.push_back({"beta_max_deg", "is required for the tracking check (or flap_travel_per_sample_deg)"});
  for (const auto& [name, peak, col] :
       {std::tuple{"peak_ch", given.peak_ch.has_value(), hist.ch.has_value()},
        {"peak_flap_rate_deg_per_tbar", given.peak_flap_rate_deg_per_tbar.has_value(),
         hist.beta_deg.has_value()},
        {"peak_power_coefficient", given.peak_power_coefficient.has_value(),
         hist.power_coefficient.has_value()},
        {"average_power_coefficient", given.average_power_coefficient.has_value(),
         hist.power_coefficient.has_value()}})
    if (peak && col) errors.push_back({name, "give it or the history column, not both"});
  top.finish();
  model_f.finish();
  full_f.finish();
  hist_f.finish();
  if (errors.empty() && !given.peak_ch && !given.peak_flap_rate_deg_per_tbar &&
      !given.peak_power_coefficient && !given.average_power_coefficient && !hist_f.present() && !have_travel)
    errors.push_back(
        {"peak_ch",
         "give the demand: peak values, a closed-loop history, or beta_max_deg with a sample period"});
  throw_if(errors);

  const opt design_ubar = flutter_ubar ? opt(*flutter_ubar * (1.0 + margin.value_or(0.0))) : ubar;
  const Sides sides = resolve_sides(top, rf, model_f, model, full_f, full, design_ubar);
  const sc::FlightCondition& ref = sides.full_scale ? *sides.full_scale : *sides.model;

  sc::ActuatorDemand demand = given;
  if (hist_f.present()) {
    const sc::ActuatorDemand h = [&] {
      try {
        return sc::compute_demand_from_history(*hist.tbar, hist.ch.value_or(std::vector<double>{}),
                                               hist.beta_deg.value_or(std::vector<double>{}),
                                               hist.power_coefficient.value_or(std::vector<double>{}));
      } catch (const sc::ScalingInputError& e) {
        throw InvalidInput(e.field(), e.message());
      }
    }();
    if (h.peak_ch) demand.peak_ch = h.peak_ch;
    if (h.peak_flap_rate_deg_per_tbar) demand.peak_flap_rate_deg_per_tbar = h.peak_flap_rate_deg_per_tbar;
    if (h.peak_power_coefficient) demand.peak_power_coefficient = h.peak_power_coefficient;
    if (h.average_power_coefficient) demand.average_power_coefficient = h.average_power_coefficient;
  }
  demand = with_fields(top, [&] { return sc::apply_safety_factor(demand, safety.value_or(1.0)); });

  std::optional<sc::TrackingCheck> tracking;
  if (have_travel) {
    // The sample period in tbar: tau / 2 pi, or seconds of the side that was given (full scale first).
    const double time_per_tbar = 2.0 * sc::pi / ref.pitch_frequency_rad_s;
    sc::TrackingInput in;
    in.travel_per_sample_deg = beta_max ? *beta_max : *travel;
    in.sample_period_tbar = te_tau ? *te_tau / (2.0 * sc::pi) : te_tbar ? *te_tbar : *te_s / time_per_tbar;
    if (rate_tbar) in.available_rate_deg_per_tbar = rate_tbar;
    if (rate_s) in.available_rate_deg_per_tbar = *rate_s * time_per_tbar;
    tracking = with_fields(top, [&] { return sc::check_tracking(in); });
  }

  json answer = {{"operation", "actuator"}};
  answer["design_ubar"] = ref.ubar;
  answer["design_ubar_source"] = flutter_ubar ? "flutter_ubar x (1 + margin_above_flutter)"
                                 : ubar       ? "ubar"
                                              : "the flight condition (speed, chord, pitch frequency)";
  answer["demand"] = {{"peak_ch", number_or_null(demand.peak_ch)},
                      {"peak_flap_rate_deg_per_tbar", number_or_null(demand.peak_flap_rate_deg_per_tbar)},
                      {"peak_power_coefficient", number_or_null(demand.peak_power_coefficient)},
                      {"peak_power_is_bound", demand.peak_power_is_bound},
                      {"average_power_coefficient", number_or_null(demand.average_power_coefficient)},
                      {"safety_factor", safety.value_or(1.0)}};
  if (sides.full_scale)
    answer["full_scale"] =
        requirement_json(sc::compute_actuator_requirement(demand, *sides.full_scale, tracking));
  if (sides.model)
    answer["model"] = requirement_json(sc::compute_actuator_requirement(demand, *sides.model, tracking));
  if (sides.ratios) {
    answer["primary"] = primary_json(*sides.ratios);
    answer["flow_ratios"] = flow_json(flow_ratios_of(*sides.ratios));
  }
  if (tracking) {
    json t = {{"travel_per_sample_deg", tracking->travel_per_sample_deg},
              {"sample_period_tbar", tracking->sample_period_tbar},
              {"sample_period_tau", tracking->sample_period_tbar * 2.0 * sc::pi},
              {"required_rate_deg_per_tbar", tracking->required_rate_deg_per_tbar},
              {"available_rate_deg_per_tbar", number_or_null(tracking->available_rate_deg_per_tbar)},
              {"travel_available_per_sample_deg", number_or_null(tracking->travel_available_per_sample_deg)},
              {"fraction_of_travel", number_or_null(tracking->fraction_of_travel)},
              {"note", tracking->note}};
    t["tracks_within_one_sample"] =
        tracking->tracks_within_one_sample ? json(*tracking->tracks_within_one_sample) : json(nullptr);
    answer["tracking"] = t;
  }
  json notes = sides.notes;
  if (demand.peak_power_is_bound)
    notes.push_back(
        "peak power bounded by peak |Ch| x peak flap rate (not simultaneous): give peak_power_coefficient "
        "or a history with power_coefficient for the actual peak");
  notes.push_back(
      "angles are not scaled; flap rates scale as 1 / n_T, hinge moments per span as n_M n_L n_T^-2, "
      "power per span as n_M n_L n_T^-3");
  answer["notes"] = notes;
  return answer;
}

// ------------------------------------------------------------------------------------------------
// Operation: atmosphere.

json op_atmosphere(const json& req) {
  Errors errors;
  Fields top(&req, "", errors);
  const auto geopotential = top.quantity_values("altitude", length_dims, Sign::any);
  const auto geometric = top.quantity_values("geometric_altitude", length_dims, Sign::any);
  const opt offset = top.number("temperature_offset_k");
  top.finish();
  if (!geopotential && !geometric && errors.empty())
    errors.push_back({"altitude",
                      "is required: altitude_m or altitude_ft (geopotential, a number or an array), "
                      "or geometric_altitude_m / _ft"});
  if (geopotential && geometric)
    errors.push_back({top.key_of("geometric_altitude"), "give altitude or geometric_altitude, not both"});
  throw_if(errors);
  json points = json::array();
  const std::vector<double>& hs = geopotential ? *geopotential : *geometric;
  const std::string key = top.key_of(geopotential ? "altitude" : "geometric_altitude");
  for (std::size_t i = 0; i < hs.size(); ++i) {
    const double H = geopotential ? hs[i] : sc::geopotential_from_geometric(hs[i]);
    sc::AtmosphereState s;
    try {
      s = sc::compute_isa(H, offset.value_or(0.0));
    } catch (const sc::ScalingInputError& e) {
      throw InvalidInput(e.field() == "altitude" ? (hs.size() > 1 ? key + "[" + std::to_string(i) + "]" : key)
                                                 : "temperature_offset_k",
                         e.message());
    }
    points.push_back({{"geopotential_altitude", in_units(s.geopotential_altitude_m, {"m", "ft"})},
                      {"geometric_altitude", in_units(s.geometric_altitude_m, {"m", "ft"})},
                      {"temperature_k", s.temperature_k},
                      {"pressure", in_units(s.pressure_pa, {"pa", "psf"})},
                      {"density", in_units(s.density_kg_m3, {"kg_m3", "slug_ft3"})},
                      {"speed_of_sound", in_units(s.speed_of_sound_m_s, {"m_s", "ft_s", "kt"})},
                      {"viscosity", in_units(s.viscosity_pa_s, {"pa_s", "slug_per_ft_s"})},
                      {"kinematic_viscosity", in_units(s.kinematic_viscosity_m2_s, {"m2_s", "ft2_s"})}});
  }
  return {{"operation", "atmosphere"},
          {"model",
           "ISA (ISO 2533) / U.S. Standard Atmosphere 1976, gamma = 1.4, R = 287.05287 J/(kg K), "
           "Sutherland viscosity; altitudes geopotential unless geometric_altitude is given"},
          {"temperature_offset_k", offset.value_or(0.0)},
          {"points", points}};
}

// ------------------------------------------------------------------------------------------------
// Operation: presets.

json op_presets(const json& req) {
  Errors errors;
  Fields top(&req, "", errors);
  top.finish();
  throw_if(errors);
  json list = json::array();
  for (const Preset& p : presets())
    list.push_back({{"name", p.name},
                    {"operation", p.operation},
                    {"description", p.description},
                    {"request", p.request()}});
  return {{"operation", "presets"}, {"presets", list}};
}

}  // namespace

std::vector<std::string> scaling_operations() {
  return {"ratios", "groups", "similarity", "convert", "actuator", "atmosphere", "presets"};
}

json handle_scaling(std::string_view operation, const json& request) {
  const std::vector<std::string> known = scaling_operations();
  if (std::find(known.begin(), known.end(), operation) == known.end()) {
    std::string names;
    for (const std::string& o : known) names += (names.empty() ? "" : ", ") + o;
    throw InvalidInput("operation",
                       "unknown scaling operation '" + std::string(operation) + "'; known: " + names);
  }
  const json empty = json::object();
  const json& doc = request.is_null() ? empty : request;
  if (!doc.is_object())
    throw InvalidInput("", "a scaling request must be a JSON object, got " + std::string(doc.type_name()));
  try {
    if (operation == "presets") return op_presets(doc);
    std::string preset;
    const json expanded = expand_preset(operation, doc, &preset);
    if (operation == "ratios") return op_ratios(expanded, preset);
    if (operation == "groups") return op_groups(expanded);
    if (operation == "similarity") return op_similarity(expanded);
    if (operation == "convert") return op_convert(expanded);
    if (operation == "actuator") return op_actuator(expanded);
    return op_atmosphere(expanded);
  } catch (const sc::ScalingInputError& e) {
    // Every library error is mapped to its field where it is called; this is the safety net.
    throw InvalidInput(e.field(), e.message());
  }
}

}  // namespace flutterlab::server
