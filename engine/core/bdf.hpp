#pragma once
// Backward differentiation formulas of order 1-3 in physical time (docs/engine.md, "Third-order
// time steps"): for y' = f(y) at step dt,
//   (c_new y_n+1 + c_n y_n + c_prev y_n-1 + c_prev2 y_n-2) / dt = f(y_n+1),
//   BDF1: 1, -1;  BDF2: 3/2, -2, 1/2;  BDF3: 11/6, -3, 3/2, -1/3.
// On a moving mesh the same weights apply to V U, and the areas' discrete GCL holds when the
// faces' sweeps over the last steps are combined as
//   c_new s(n -> n+1) + sweep_prev s(n-1 -> n) + sweep_prev2 s(n-2 -> n-1),
// sweep_prev = c_new + c_n, sweep_prev2 = c_new + c_n + c_prev (so that the sum telescopes to
// c_new V_n+1 + c_n V_n + c_prev V_n-1 + c_prev2 V_n-2 for V_k+1 - V_k = dt s(k -> k+1)).
// BDF2 and BDF3 are zero-stable; BDF2 is A-stable, BDF3 A(86 deg)-stable, and its error constant
// is 3/22 h^4 y'''' against BDF2's 2/9 h^3 y''' (about ten times smaller at 40 steps a cycle).
#include <algorithm>

namespace flutterlab {

struct BdfWeights {
  int order = 1;
  double c_new = 1.0, c_n = -1.0, c_prev = 0.0, c_prev2 = 0.0;
  double sweep_prev = 0.0, sweep_prev2 = 0.0;

  /// The weights of BDF `order` (1, 2 or 3; the scheme's order capped by the levels it has).
  static constexpr BdfWeights of_order(int order) {
    BdfWeights w;
    w.order = std::clamp(order, 1, 3);
    if (w.order == 2) {
      w.c_new = 1.5;
      w.c_n = -2.0;
      w.c_prev = 0.5;
      w.sweep_prev = -0.5;
    } else if (w.order == 3) {
      w.c_new = 11.0 / 6.0;
      w.c_n = -3.0;
      w.c_prev = 1.5;
      w.c_prev2 = -1.0 / 3.0;
      w.sweep_prev = -7.0 / 6.0;
      w.sweep_prev2 = 1.0 / 3.0;
    }
    return w;
  }
};

}  // namespace flutterlab
