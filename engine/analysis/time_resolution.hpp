#pragma once
// Whether a dual-time run's step resolves the response it computed. BDF2 (the physical-time scheme
// of dual time, engine/flow/euler_dual_time.cpp) advances y' = i omega y with the right amplitude to
// fourth order but puts the frequency low by about (omega dt)^2 / 3: 1 % at 36 steps per cycle,
// 4.3 % at 16 and 11 % at 9 (the exact root of the scheme; docs/engine.md, Time steps that resolve
// the response).
#include <optional>

namespace flutterlab::analysis {

/// How far BDF `order` (2 or 3, numerics.time_order) puts the frequency of y' = i omega y low at
/// this many steps per cycle, relative: 1 - (phase per step of the scheme's principal root) /
/// (omega dt); BDF2 (omega dt)^2 / 3 to leading order, BDF3 fourth order (0.02 % at 40 steps).
double bdf_frequency_error(int order, double steps_per_cycle);

/// The steps per tbar a response needs for at least `min_steps_per_cycle` per cycle, from the
/// frequency ratio its run at `steps_per_tbar` gave (omega / omega_alpha, so frequency_ratio
/// cycles per tbar). The measured frequency is the BDF's of `order`, low by bdf_frequency_error: the
/// count is made for the frequency whose BDF value it is (5 % added, so that the next run lands above the
/// minimum where the response's frequency is not exactly a linear mode's).
/// Nothing when the run already had enough, or the frequency is not a positive number.
std::optional<int> steps_per_tbar_to_resolve(double frequency_ratio, int steps_per_tbar,
                                             int min_steps_per_cycle, int order = 2);

}  // namespace flutterlab::analysis
