#include "keyword_options.h"

#include <sstream>

#include "cli11_app.h"
#include "windborne/errors.h"

namespace py = pybind11;

namespace wb::python {

namespace {

bool isNumber(const py::handle& v)
{
	return !py::isinstance<py::bool_>(v) && (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v) ||
	                                         py::hasattr(v, "__index__") || py::hasattr(v, "__float__"));
}

// an int (or an object with __index__) as its digits, any other number as repr(float(v))
std::string numberText(const py::handle& v)
{
	if (py::isinstance<py::int_>(v) || py::hasattr(v, "__index__")) return py::str(py::int_(py::reinterpret_borrow<py::object>(v)));
	return py::repr(py::float_(py::reinterpret_borrow<py::object>(v)));
}

std::string valueText(const std::string& option, const py::handle& v)
{
	if (v.is_none()) return "";
	if (py::isinstance<py::str>(v)) return v.cast<std::string>();
	// True for an option that is not a flag: the option's parser refuses the text
	if (py::isinstance<py::bool_>(v)) return py::str(v);
	if (isNumber(v)) return numberText(v);
	if (py::isinstance<py::sequence>(v) && py::len(v) > 0) {
		std::string text;
		bool numbers = true;
		for (const py::handle& e : v) {
			numbers = numbers && isNumber(e);
			if (numbers) text += (text.empty() ? "" : ",") + numberText(e);
		}
		if (numbers) return text;
	}
	throw InputError("--" + option + " = " + std::string(py::repr(v)) +
	                 " is not accepted: must be a number, a sequence of numbers, a str or None");
}

}  // namespace

void KeywordHelp::group(const std::string& title, const std::string& description)
{
	m_text += "\n" + title + (description.empty() ? "" : " (" + description + ")") + ":\n";
}

void KeywordHelp::line(const OptionInfo& o, const std::string& help)
{
	if (m_omit.count(o.name)) return;
	std::string keyword = o.name;
	for (char& ch : keyword)
		if (ch == '-') ch = '_';
	m_text += "    " + keyword + ": " + help + "\n";
}

void KeywordHelp::number(const OptionInfo& o, double& value, const Range& range) { line(o, helpNumber(o, value, range)); }
void KeywordHelp::integer(const OptionInfo& o, long& value, long lo, long hi) { line(o, helpInteger(o, value, lo, hi)); }
void KeywordHelp::choice(const OptionInfo& o, std::string& value, const std::vector<std::string>& allowed)
{
	line(o, helpChoice(o, value, allowed));
}
void KeywordHelp::inputFile(const OptionInfo& o, std::string& path) { line(o, helpText(o, path)); }
void KeywordHelp::text(const OptionInfo& o, std::string& value) { line(o, helpText(o, value)); }
void KeywordHelp::flag(const OptionInfo& o, bool& value)
{
	line(o, o.help + " (True or False, default False)" + (o.note.empty() ? "" : "; " + o.note));
}
void KeywordHelp::vector(const OptionInfo& o, double* values, int n, const Range& component)
{
	line(o, helpVector(o, values, n, component));
}

std::vector<std::string> keywordArguments(const py::kwargs& options, const std::set<std::string>& flags)
{
	std::vector<std::string> args;
	for (const auto& item : options) {
		std::string name = item.first.cast<std::string>();
		for (char& ch : name)
			if (ch == '_') ch = '-';
		if (flags.count(name)) {
			if (!py::isinstance<py::bool_>(item.second))
				throw InputError("--" + name + " = " + std::string(py::repr(item.second)) +
				                 " is not accepted: must be True or False");
			if (item.second.cast<bool>()) args.push_back("--" + name);
			continue;
		}
		args.push_back("--" + name);
		args.push_back(valueText(name, item.second));
	}
	return args;
}

void parseKeywordArguments(CLI::App& app, const std::vector<std::string>& args)
{
	// CLI11 reads argv[1..argc)
	std::vector<const char*> argv{"windborne"};
	for (const std::string& a : args) argv.push_back(a.c_str());
	std::ostringstream unused;
	parseToolCommandLine(app, static_cast<int>(argv.size()), argv.data(), unused);
}

}  // namespace wb::python
