#pragma once
// The first harmonic of a periodic history: for y(t) ~ m + A sin(2 pi tbar) + B cos(2 pi tbar) over
// the last whole period of tbar (kind forced's histories: tbar in cycles of the motion),
//   A = 2/N sum y sin,  B = 2/N sum y cos,
// returned as the complex response A + i B to a unit sin(2 pi tbar) input: amplitude |A + i B|, phase
// lead arg(A + i B) (y = Re(H e^(i w t)) for x = Re(-i e^(i w t)) = sin gives H = A + i B). The samples
// are the rows with tbar in (tbar_end - 1, tbar_end]; they must cover the period evenly.
#include <complex>
#include <vector>

namespace flutterlab::analysis {

std::complex<double> first_harmonic(const std::vector<double>& tbar, const std::vector<double>& y);

}  // namespace flutterlab::analysis
