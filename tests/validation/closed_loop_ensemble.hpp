#pragma once
// The closed-loop claims that hold over learning seeds, not for every seed: the thresholds the
// ensemble tests assert and docs/validation.md reports, with the measurement they come from.
// Shared by tests/validation/closed_loop_theodorsen_test.cpp and flutterlab_validate.
//
// Measured (issue 21): fig4 with Theodorsen's aerodynamics at Ubar 3.0 (the preset's rate law)
// suppresses in 133 of learning seeds 1-200, p = 0.665 (standard error 0.033); seeds 1-10: 6,
// seeds 1-20: 14. Recorded with
//   for s in $(seq 200); do build/server/flutterlab run --preset fig4
//     --set flow.aero_model=theodorsen --set controller.seed=$s --quiet
//     | grep -o '"suppressed":[a-z]*'; done | sort | uniq -c            (one line)
// k = 8 is the 1st percentile of Binomial(20, 0.665): P(X < 8) = 0.004, so 20 other seeds from
// the same distribution pass 996 times in 1,000 (and 979 in 1,000 at p = 0.598, two standard
// errors low); a loop whose rate fell to 0.37 or below would fail more often than not.
//
// With Euler aerodynamics on the paper mesh (tests/slow/closed_loop_euler_test.cpp; the presets as
// they are, learning seeds 1-20, recorded with build/server/flutterlab run --preset NAME
// --set controller.seed=S --quiet, summary suppressed), remeasured in issue 21 on the engine whose
// dual time iterates each step until its residual fell 2 orders (cap 50):
//   fig4: 20 of 20. Nothing lost, so p is taken at its 95 % lower bound 0.05^(1/20) = 0.861;
//         k = 13, P(X < 13) = 0.004 there; a rate of 0.62 or below fails more often than not.
//   fig5: 17 of 20 (lost: seeds 3, 9, 10), p = 0.85; k = 13, P(X < 13) = 0.006; a rate of 0.62 or
//         below fails more often than not.
//   fig6: 5 of 20 (suppressed: 2, 6, 13, 16, 18), p = 0.25; k = 1, P(X < 1) = 0.003; a rate of 0.03
//         or below fails more often than not. This no longer reproduces the paper's Fig. 6 (most
//         seeds), so its test is named Regression; docs/control.md, "The Euler ensembles on the
//         converged engine".
// Remeasured 24 December 2026 with the extrapolated start on 2 dual-time levels (the defaults since):
//   fig4 20 of 20 (k 13 as above); fig5 19 of 20 (lost: seed 19), p = 0.95, k = 16, P(X < 16) =
//   0.003, a rate of 0.76 or below fails more often than not; fig6 5 of 20, the same seeds (k 1).
// Measured first (issue 21) with 30 single-grid iterations per step: fig4 20 of 20 (k 13), fig5 16
// of 20 (lost 8, 10, 14, 19; k 12), fig6 11 of 20 (k 6).
// Each k is the 1st percentile of Binomial(20, p), as for fig4 with Theodorsen above.
namespace flutterlab::closed_loop_ensemble {

inline constexpr int fig4_theodorsen_k20 = 8;
inline constexpr int fig4_euler_k20 = 13;
inline constexpr int fig5_euler_k20 = 16;
inline constexpr int fig6_euler_k20 = 1;

}  // namespace flutterlab::closed_loop_ensemble
