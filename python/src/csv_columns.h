// windborne Python module: a numeric CSV text as NumPy columns.
#ifndef WINDBORNE_PYTHON_CSV_COLUMNS_H
#define WINDBORNE_PYTHON_CSV_COLUMNS_H

#include <string>

#include <pybind11/pybind11.h>

namespace wb::python {

// The columns of a CSV text whose first line names them and whose other lines hold numbers (the
// trajectory CSV, trajectory_csv.h): a dict from each header name, in header order, to a float64
// array with one element per row. The numbers are read back from the text exactly (the writers
// print the shortest round-trip text), so the arrays hold the doubles of the file. Throws
// wb::InputError naming `source` and the line for a malformed text.
pybind11::dict csvColumns(const std::string& csv, const std::string& source);

}  // namespace wb::python

#endif
