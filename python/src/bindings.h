// windborne Python module: each part of the module registers itself with one function.
#ifndef WINDBORNE_PYTHON_BINDINGS_H
#define WINDBORNE_PYTHON_BINDINGS_H

#include <pybind11/pybind11.h>

namespace wb::python {

// fly(), sweep() and the Flight result (flight_binding.cpp).
void bindFlight(pybind11::module_& m);
// SceneDef, BuildingDef, PlateDef, SceneWind and Scene (scene_binding.cpp).
void bindScene(pybind11::module_& m);
// The flat-plate coefficients and the rotating-plate tables (coefficients_binding.cpp).
void bindCoefficients(pybind11::module_& m);

}  // namespace wb::python

#endif
