# flutterlab_equations: the paper's formulas that both the engine and the scaling module use
# (Eqs. 32-34: nondimensional hinge moment and power, the time average of Eq. 34). It depends on
# nothing, so scaling/ can use it without depending on engine/ (docs/design.md 1).
add_library(flutterlab_equations STATIC hinge_power.cpp)
target_include_directories(flutterlab_equations PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flutterlab_equations PRIVATE flutterlab_warnings)
