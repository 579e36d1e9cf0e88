// windborne demos: numeric CSV tables as wb_plotcsv reads them.
//
// A header row of column names (comma separated, trimmed), then rows of numbers with as many cells
// as the header; blank lines and lines starting with '#' are skipped. An empty cell, "nan", "NaN"
// or "null" is a gap (NaN: it breaks a plotted line); any other cell must be a number in full
// (strtod: "1.5", "-2e3"). Every error is a wb::InputError naming the source and the row.
#ifndef WINDBORNE_DEMOS_CSV_TABLE_H
#define WINDBORNE_DEMOS_CSV_TABLE_H

#include <string>
#include <vector>

namespace wb {

struct CsvTable {
	std::vector<std::string> names;
	std::vector<std::vector<double>> cols;  // one per name, all of the same length

	// The column called `name`; throws InputError listing the columns of `source`.
	const std::vector<double>& column(const std::string& name, const std::string& source) const;
};

// Parses CSV text; `source` names it in errors (a path).
CsvTable parseCsvTable(const std::string& text, const std::string& source);
// Reads and parses the file at `path`.
CsvTable readCsvTable(const std::string& path);

}  // namespace wb

#endif
