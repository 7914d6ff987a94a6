#pragma once
// The airfoil the flow tests run on (one definition for every test file of the folder).
#include "engine/geometry/airfoil.hpp"

namespace flutterlab::flow {
inline const geometry::Airfoil naca0012 = geometry::Airfoil::from_name("NACA0012");
}  // namespace flutterlab::flow
