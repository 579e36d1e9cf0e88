#include "python_signals.h"

#include <pybind11/pybind11.h>

namespace wb::python {

bool pythonSignalPending()
{
	pybind11::gil_scoped_acquire acquire;
	return PyErr_CheckSignals() != 0;
}

}  // namespace wb::python
