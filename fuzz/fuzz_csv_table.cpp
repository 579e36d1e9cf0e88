// libFuzzer target: wb_plotcsv's CSV reader (demos/common/csv_table.h) on arbitrary text. A bad
// table must be a wb::InputError; a table that parses has one column per name, all of one length.
#include "csv_table.h"

#include "windborne/errors.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
	const std::string text(reinterpret_cast<const char*>(data), size);
	try
	{
		const wb::CsvTable t = wb::parseCsvTable(text, "fuzz.csv");
		if (t.cols.size() != t.names.size())
			std::abort();
		for (const auto& c : t.cols)
			if (c.size() != t.cols.front().size())
				std::abort();
		if (!t.names.empty())
			t.column(t.names.front(), "fuzz.csv");
	}
	catch (const wb::InputError&)
	{
	}
	return 0;
}
