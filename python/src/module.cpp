// windborne Python module: the module object, its exceptions and its parts.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "provenance.h"
#include "windborne/errors.h"

PYBIND11_MODULE(windborne, m)
{
	m.doc() = "windborne: flight of plate-type windborne debris on Bullet (double precision). SI units; world axes "
	          "X along-wind, Y up (ground y = 0), Z crosswind. Bad input raises ValueError with the tools' one-line "
	          "message.";
	m.attr("__version__") = wb::windborneVersion();
	// wb::InputError is a std::invalid_argument, which pybind11 raises as ValueError
	pybind11::register_exception<wb::SimulationError>(m, "SimulationError", PyExc_RuntimeError);
	wb::python::bindFlight(m);
	wb::python::bindScene(m);
	wb::python::bindCoefficients(m);
}
