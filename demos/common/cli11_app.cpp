#include "cli11_app.h"

#include <ostream>

#include "windborne/errors.h"

namespace wb {

namespace {

// the long names of every option the app takes: its groups' first, then its own (help, version)
std::string knownOptions(const CLI::App& app)
{
	std::string list;
	auto addAll = [&list](const CLI::App& a) {
		for (const CLI::Option* opt : a.get_options())
			if (opt->nonpositional()) list += (list.empty() ? "" : ", ") + opt->get_name();
	};
	for (const CLI::App* g : app.get_subcommands([](const CLI::App* s) { return s->get_name().empty(); })) addAll(*g);
	addAll(app);
	return list;
}

bool startsWith(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

// breaks a help text into lines of at most `width` characters at spaces (CLI11 indents them)
std::string wrapped(const std::string& text, std::size_t width = 72)
{
	std::string out, line, word;
	auto flushWord = [&] {
		if (word.empty()) return;
		if (!line.empty() && line.size() + 1 + word.size() > width) {
			out += line + "\n";
			line.clear();
		}
		line += (line.empty() ? "" : " ") + word;
		word.clear();
	};
	for (char ch : text) {
		if (ch == ' ') flushWord();
		else word += ch;
	}
	flushWord();
	return out + line;
}

}  // namespace

void setupToolApp(CLI::App& app, const std::string& versionLine)
{
	// help and version act as soon as they are read, before any value is checked
	app.set_help_flag();
	app.add_flag_callback("-h,--help", [] { throw CLI::CallForHelp(); }, "print this help and exit")->trigger_on_parse();
	app.set_version_flag("--version", versionLine, "print the version and exit")->trigger_on_parse();
	app.failure_message(toolFailureMessage);
	app.get_formatter()->column_width(30);
}

void Cli11Options::group(const std::string& title, const std::string& description)
{
	m_target = m_app.add_option_group(title, wrapped(description));
}

CLI::Option* Cli11Options::add(const OptionInfo& o, const std::string& help,
                               std::function<void(const std::string&)> check,
                               std::function<void(const std::string&)> assign)
{
	CLI::Option* opt = m_target->add_option(
	    "--" + o.name,
	    [assign](const CLI::results_t& r) {
		    assign(r.front());
		    return true;
	    },
	    wrapped(help));
	opt->option_text(o.metavar);
	opt->expected(1);
	opt->multi_option_policy(CLI::MultiOptionPolicy::Throw);
	// the validator's message is the product's whole line (toolFailureMessage strips CLI11's prefix)
	opt->check(CLI::Validator(
	    [check](std::string& s) {
		    try {
			    check(s);
		    } catch (const InputError& e) {
			    return std::string(e.what());
		    }
		    return std::string();
	    },
	    "", ""));
	return opt;
}

void Cli11Options::number(const OptionInfo& o, double& value, const Range& range)
{
	if (omitted(o)) return;
	add(
	    o, helpNumber(o, value, range), [o, range](const std::string& s) { checkNumber(o, parseOptionNumber(o, s), range); },
	    [o, &value](const std::string& s) { value = parseOptionNumber(o, s); });
}

void Cli11Options::integer(const OptionInfo& o, long& value, long lo, long hi)
{
	if (omitted(o)) return;
	add(
	    o, helpInteger(o, value, lo, hi),
	    [o, lo, hi](const std::string& s) { checkInteger(o, parseOptionInteger(o, s), lo, hi); },
	    [o, &value](const std::string& s) { value = parseOptionInteger(o, s); });
}

void Cli11Options::choice(const OptionInfo& o, std::string& value, const std::vector<std::string>& allowed)
{
	if (omitted(o)) return;
	add(
	    o, helpChoice(o, value, allowed), [o, allowed](const std::string& s) { checkChoice(o, s, allowed); },
	    [&value](const std::string& s) { value = s; });
}

void Cli11Options::inputFile(const OptionInfo& o, std::string& path)
{
	if (omitted(o)) return;
	add(
	    o, helpText(o, path), [o](const std::string& s) { checkInputFile(o, s); },
	    [&path](const std::string& s) { path = s; });
}

void Cli11Options::text(const OptionInfo& o, std::string& value)
{
	if (omitted(o)) return;
	add(
	    o, helpText(o, value), [](const std::string&) {}, [&value](const std::string& s) { value = s; });
}

void Cli11Options::flag(const OptionInfo& o, bool& value)
{
	if (omitted(o)) return;
	CLI::Option* opt = m_target->add_flag("--" + o.name, value, wrapped(o.note.empty() ? o.help : o.help + "; " + o.note));
	opt->multi_option_policy(CLI::MultiOptionPolicy::Throw);
}

void Cli11Options::vector(const OptionInfo& o, double* values, int n, const Range& component)
{
	if (omitted(o)) return;
	add(
	    o, helpVector(o, values, n, component),
	    [o, n, component](const std::string& s) {
		    const std::vector<double> v = parseOptionVector(o, s, n);
		    checkVector(o, v.data(), n, component);
	    },
	    [o, n, values](const std::string& s) {
		    const std::vector<double> v = parseOptionVector(o, s, n);
		    for (int k = 0; k < n; ++k) values[k] = v[std::size_t(k)];
	    });
}

void Cli11Options::custom(const OptionInfo& o, std::function<void(const std::string&)> check,
                          std::function<void(const std::string&)> assign)
{
	if (omitted(o)) return;
	add(o, o.help, std::move(check), std::move(assign));
}

void Cli11Options::repeatedText(const OptionInfo& o, std::vector<std::string>& values)
{
	if (omitted(o)) return;
	const std::string help = o.help + " (repeatable" + (o.note.empty() ? ")" : "); " + o.note);
	CLI::Option* opt = m_target->add_option(
	    "--" + o.name,
	    [&values](const CLI::results_t& r) {
		    values.insert(values.end(), r.begin(), r.end());
		    return true;
	    },
	    wrapped(help));
	opt->option_text(o.metavar);
	opt->expected(1);
	opt->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

bool parseToolCommandLine(CLI::App& app, int argc, const char* const* argv, std::ostream& out)
{
	try {
		app.parse(argc, argv);
	} catch (const CLI::CallForHelp&) {
		out << app.help();
		return false;
	} catch (const CLI::CallForVersion& e) {
		out << e.what() << "\n";
		return false;
	} catch (const CLI::ParseError& e) {
		throw InputError(toolFailureMessage(&app, e));
	}
	return true;
}

std::string toolFailureMessage(const CLI::App* app, const CLI::Error& e)
{
	// the subcommand being parsed, if any: its options are the ones the message lists
	while (app) {
		const CLI::App* chosen = nullptr;
		for (const CLI::App* s : app->get_subcommands())
			if (!s->get_name().empty()) chosen = s;
		if (!chosen) break;
		app = chosen;
	}
	const std::string what = e.what();
	// CLI11 prefixes the option's name: "--mass: <message>"
	const std::size_t colon = what.find(": ");
	const std::string name = colon == std::string::npos ? "" : what.substr(0, colon);
	if (dynamic_cast<const CLI::ValidationError*>(&e)) return colon == std::string::npos ? what : what.substr(colon + 2);
	if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && app && startsWith(name, "-")) {
		const CLI::Option* opt = app->get_option_no_throw(name);
		if (opt && opt->count() > 1) return "option " + name + " is given more than once";
		return "option " + name + " needs a value" + (opt ? " (" + opt->get_option_text() + ")" : std::string());
	}
	if (dynamic_cast<const CLI::ExtrasError*>(&e) && app) {
		const std::vector<std::string> rest = app->remaining();
		if (!rest.empty()) {
			const std::string& arg = rest.front();
			if (arg.size() > 1 && arg[0] == '-')
				return "unknown option " + arg.substr(0, arg.find('=')) + ": known options are " + knownOptions(*app);
			return "argument '" + arg + "' is not an option: options are " + knownOptions(*app);
		}
	}
	return what;
}

}  // namespace wb
