#include "csv_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "windborne/errors.h"

namespace wb {

namespace {

std::vector<std::string> split(const std::string& s, char sep)
{
	std::vector<std::string> out;
	std::string cur;
	std::istringstream in(s);
	while (std::getline(in, cur, sep)) out.push_back(cur);
	if (!s.empty() && s.back() == sep) out.push_back("");
	return out;
}

std::string trim(const std::string& s)
{
	const auto a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
	return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// the whole cell as a number (strtod), else an error naming where it is
double cellNumber(const std::string& where, const std::string& text)
{
	char* end = nullptr;
	const double v = std::strtod(text.c_str(), &end);
	if (text.empty() || end != text.c_str() + text.size()) throw InputError(where + " = '" + text + "' is not a number");
	return v;
}

}  // namespace

const std::vector<double>& CsvTable::column(const std::string& name, const std::string& source) const
{
	for (std::size_t c = 0; c < names.size(); ++c)
		if (names[c] == name) return cols[c];
	std::string known;
	for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
	throw InputError("--series column '" + name + "' is not in " + source + " (columns: " + known + ")");
}

CsvTable parseCsvTable(const std::string& text, const std::string& source)
{
	std::istringstream in(text);
	CsvTable t;
	std::string line;
	bool header = false;
	long row = 0;
	while (std::getline(in, line)) {
		line = trim(line);
		if (line.empty() || line[0] == '#') continue;
		const auto cells = split(line, ',');
		if (!header) {
			for (const auto& c : cells) t.names.push_back(trim(c));
			t.cols.assign(t.names.size(), {});
			header = true;
			continue;
		}
		++row;
		if (cells.size() != t.names.size())
			throw InputError(source + " row " + std::to_string(row) + " has " + std::to_string(cells.size()) +
			                 " cells, the header has " + std::to_string(t.names.size()));
		for (std::size_t c = 0; c < cells.size(); ++c) {
			const std::string v = trim(cells[c]);
			// empty, "nan" or "null" cells break the line
			if (v.empty() || v == "nan" || v == "null" || v == "NaN") t.cols[c].push_back(std::nan(""));
			else t.cols[c].push_back(cellNumber(source + " row " + std::to_string(row), v));
		}
	}
	if (!header) throw InputError("--series file '" + source + "' has no header row");
	return t;
}

CsvTable readCsvTable(const std::string& path)
{
	std::ifstream f(path, std::ios::binary);
	if (!f) throw InputError("--series file '" + path + "' cannot be read");
	std::ostringstream text;
	text << f.rdbuf();
	return parseCsvTable(text.str(), path);
}

}  // namespace wb
