#include "csv_columns.h"

#include <charconv>
#include <vector>

#include <pybind11/numpy.h>

#include "windborne/errors.h"

namespace py = pybind11;

namespace wb::python {

namespace {

std::vector<std::string> split(const std::string& line)
{
	std::vector<std::string> cells;
	std::size_t start = 0;
	while (true) {
		const std::size_t comma = line.find(',', start);
		cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
		if (comma == std::string::npos) return cells;
		start = comma + 1;
	}
}

}  // namespace

py::dict csvColumns(const std::string& csv, const std::string& source)
{
	std::size_t pos = csv.find('\n');
	const std::vector<std::string> names = split(csv.substr(0, pos));
	std::vector<std::vector<double>> columns(names.size());
	long line = 1;
	while (pos != std::string::npos && pos + 1 < csv.size()) {
		const std::size_t start = pos + 1;
		pos = csv.find('\n', start);
		const std::size_t end = pos == std::string::npos ? csv.size() : pos;
		++line;
		std::size_t k = 0;
		const char* p = csv.data() + start;
		const char* const last = csv.data() + end;
		while (true) {
			double v = 0;
			const std::from_chars_result r = std::from_chars(p, last, v);
			if (r.ec != std::errc() || k >= names.size() || (r.ptr != last && *r.ptr != ','))
				throw InputError(source + ", line " + std::to_string(line) + ": not " + std::to_string(names.size()) +
				                 " numbers separated by commas");
			columns[k++].push_back(v);
			if (r.ptr == last) break;
			p = r.ptr + 1;
		}
		if (k != names.size())
			throw InputError(source + ", line " + std::to_string(line) + ": " + std::to_string(k) + " cells, expected " +
			                 std::to_string(names.size()));
	}
	py::dict out;
	for (std::size_t k = 0; k < names.size(); ++k)
		out[py::str(names[k])] = py::array_t<double>(static_cast<py::ssize_t>(columns[k].size()), columns[k].data());
	return out;
}

}  // namespace wb::python
