// windborne demos: tool command lines on CLI11 (header-only, third_party_notes/cli11.md) with the
// product's error contract.
//
// setupToolApp() gives a CLI::App the flags -h/--help and --version, both acting as soon as they
// are read (so `--mass -1 --help` prints the help). Cli11Options registers an option table
// (option_table.h) on the app, one CLI11 option group per table group: every option takes exactly
// one value ("--mass 3" or "--mass=3"), checked by a validator whose message is the product's one
// line, and converted by our strict parser ("3kg", "nan", "1e999" are errors; CLI11's own
// conversion reads through long double, which can round differently from strtod).
// parseToolCommandLine() turns every CLI11 error into a wb::InputError naming the option:
//   unknown option     "unknown option --bogus: known options are --help, --version, --model, ..."
//   positional         "argument 'file.csv' is not an option: options are ..."
//   missing value      "option --mass needs a value (M)"
//   repeated option    "option --mass is given more than once"
//   bad value          "--mass = -1 kg is out of range: must be > 0 kg"
// runToolMain (cli.h) prints it as "<tool>: <message>" on stderr and exits with status 2.
#ifndef WINDBORNE_DEMOS_CLI11_APP_H
#define WINDBORNE_DEMOS_CLI11_APP_H

#include <functional>
#include <iosfwd>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "option_table.h"

namespace wb {

// Replaces CLI11's help flag by -h/--help and adds --version printing `versionLine`; sets the
// failure message formatter and the help layout.
void setupToolApp(CLI::App& app, const std::string& versionLine);

// Registers visited options on `app`. group() opens a CLI11 option group; options visited before
// any group() go to the app's own list.
class Cli11Options : public OptionVisitor {
public:
	explicit Cli11Options(CLI::App& app) : m_app(app), m_target(&app) {}
	// Names (without dashes) of table options this tool does not offer.
	void omit(std::set<std::string> names) { m_omit = std::move(names); }

	void group(const std::string& title, const std::string& description) override;
	void number(const OptionInfo& o, double& value, const Range& range) override;
	void integer(const OptionInfo& o, long& value, long lo, long hi) override;
	void choice(const OptionInfo& o, std::string& value, const std::vector<std::string>& allowed) override;
	void inputFile(const OptionInfo& o, std::string& path) override;
	void text(const OptionInfo& o, std::string& value) override;
	void flag(const OptionInfo& o, bool& value) override;
	void vector(const OptionInfo& o, double* values, int n, const Range& component) override;

	// An option taking one value whose help line is o.help as written (the caller states the
	// default): `check` throws InputError for a bad value, `assign` stores a good one.
	void custom(const OptionInfo& o, std::function<void(const std::string&)> check,
	            std::function<void(const std::string&)> assign);

	// A text option that may be given several times, each time with one value; the values are
	// appended to `values` in command-line order (not an option-table visit: tools call it directly).
	void repeatedText(const OptionInfo& o, std::vector<std::string>& values);

private:
	// one value, the validator `check` (returns "" or the message), then `assign`
	CLI::Option* add(const OptionInfo& o, const std::string& help, std::function<void(const std::string&)> check,
	                 std::function<void(const std::string&)> assign);
	bool omitted(const OptionInfo& o) const { return m_omit.count(o.name) != 0; }

	CLI::App& m_app;
	CLI::App* m_target;
	std::set<std::string> m_omit;
};

// Parses argv[1..argc). Returns false if --help or --version was given: the text is printed on
// `out` and the tool exits 0 without doing anything else. Throws wb::InputError with the
// one-line message for every command-line error.
bool parseToolCommandLine(CLI::App& app, int argc, const char* const* argv, std::ostream& out);

// The one-line message for a CLI11 error (the app's failure message formatter).
std::string toolFailureMessage(const CLI::App* app, const CLI::Error& e);

}  // namespace wb

#endif
