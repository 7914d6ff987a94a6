#pragma once
// The paper's 64A006 flight condition for the scaling tests: rho = 0.0023769 slug/ft^3,
// a = 1100 ft/s, c = 10 ft, M = 0.85, Ubar = 3.
#include "scaling/units.hpp"
#include "scaling/wing_description.hpp"

namespace flutterlab::scaling {
inline FlightCondition paper_condition() {
  WingDescription w;
  w.semichord_m = 5.0 * foot_m;
  w.density_kg_m3 = 0.0023769 * find_unit("slug_ft3")->to_si;
  w.mach = 0.85;
  w.speed_of_sound_m_s = 1100.0 * foot_m;
  return resolve_flight_condition(w, 3.0);
}
}  // namespace flutterlab::scaling
