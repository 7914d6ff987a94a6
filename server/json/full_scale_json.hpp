#pragma once
// From a finished run to full scale in one step: the scaling module's convert and actuator
// operations (Eqs. 31-34) fed with a result's own case (Ubar, mu, Mach, the section's frequency
// ratios, the actuator and sampling), its histories and its half-decay window, at a full-scale
// condition the caller names. Used by POST /v1/jobs/{id}/full-scale, by {"job": ID} in
// /v1/scaling/convert and /v1/scaling/actuator, and by `flutterlab scale full-scale`.
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace flutterlab::server {

/// The result holds nothing to take to full scale (no history with hinge moment): the reason.
class NothingToScale : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `request` (a convert or actuator request) with what the result knows filled in where the
/// request does not say it: ubar, mass_ratio, history (tbar, ch, beta_deg, power_coefficient),
/// tbar_1 / tbar_2 (the half-decay window; the whole run when the loop did not halve) and, for the
/// actuator, the sampling period and rate. A full_scale.mach other than the run's is refused
/// (InvalidInput naming full_scale.mach): the run's loads hold at its Mach number only.
nlohmann::json request_with_result(const nlohmann::json& result, nlohmann::json request, bool actuator);

/// The whole full-scale answer of a result: conditions and scales, the time axis in seconds, hinge
/// moment and power histories (per span, and for the span when given), their peaks with the time
/// of each, the average and average positive power over the window, the full-scale frequencies of
/// the section's modes and of the response or flutter, the flap rate, and the actuator sizing with
/// its tracking verdict. `request`: {"full_scale": condition, "window_tbar": [a, b],
/// "safety_factor": s} or {"preset": "paper"} (sea level, 10-ft chord, a = 1100 ft/s, 1-ft span).
/// Throws InvalidInput naming the field, NothingToScale for a result without hinge-moment history.
nlohmann::json full_scale_answer(const nlohmann::json& result, const nlohmann::json& request);

}  // namespace flutterlab::server
