// windborne Python module: summaries as Python values, converted in this one place.
#ifndef WINDBORNE_PYTHON_JSON_TO_PYTHON_H
#define WINDBORNE_PYTHON_JSON_TO_PYTHON_H

#include <pybind11/pybind11.h>

#include "json.h"

namespace wb::python {

// null -> None, booleans -> bool, numbers -> float (an integral value that a summary writes as
// an integer, e.g. "steps": 1000, -> int), strings -> str, arrays -> list, objects -> dict in the
// JSON's key order. The values are those json.load() gives for the file the tools write.
pybind11::object toPython(const Json& j);

}  // namespace wb::python

#endif
