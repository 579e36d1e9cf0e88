#include "json_to_python.h"

#include <string>

namespace py = pybind11;

namespace wb::python {

namespace {

// a number as Python's json module reads the text the tools write: an int when that text has no
// fraction and no exponent ("1000"), else a float
py::object number(double v)
{
	const std::string text = jsonNumber(v);
	if (text.find_first_of(".eE") == std::string::npos) return py::int_(std::stoll(text));
	return py::float_(v);
}

}  // namespace

py::object toPython(const Json& j)
{
	switch (j.type()) {
	case Json::Type::Null:
		return py::none();
	case Json::Type::Bool:
		return py::bool_(j.asBool());
	case Json::Type::Number:
		return number(j.asNumber());
	case Json::Type::String:
		return py::str(j.asString());
	case Json::Type::Array: {
		py::list list;
		for (const Json& e : j.elements()) list.append(toPython(e));
		return std::move(list);
	}
	case Json::Type::Object: {
		py::dict dict;
		for (const auto& m : j.members()) dict[py::str(m.first)] = toPython(m.second);
		return std::move(dict);
	}
	}
	return py::none();
}

}  // namespace wb::python
