// windborne demos: configuration files (TOML, read with toml++; third_party_notes/tomlplusplus.md).
// A file is read once into a small tree of ConfigNode (numbers, strings, booleans, arrays, tables,
// each with its line and column), so no other source needs the TOML library. ConfigTable reads a
// table key by key and remembers which keys were read: finish() then refuses any key the tool does
// not know ("unknown key 'alpha00' in [plate] (scene.toml:4): known keys are ..."). Every error is a
// wb::InputError whose message starts with "FILE:LINE:".
#ifndef WINDBORNE_DEMOS_CONFIG_FILE_H
#define WINDBORNE_DEMOS_CONFIG_FILE_H

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace wb::config {

// One value of a configuration file. Integers are held as doubles (exact below 2^53).
struct ConfigNode
{
	enum class Kind
	{
		Number,
		String,
		Boolean,
		Array,
		Table
	};
	Kind kind = Kind::Table;
	double number = 0.0;
	bool isInteger = false;  // written without a fraction or exponent (`3`, not `3.0`)
	std::string text;        // Kind::String
	bool flag = false;       // Kind::Boolean
	std::vector<ConfigNode> items;                              // Kind::Array
	std::vector<std::pair<std::string, ConfigNode>> members;    // Kind::Table, in file order
	std::string file;  // where it was written
	int line = 0;
	int column = 0;

	// "scene.toml:12"
	std::string where() const;
	// "a number", "a string", "a table" ...
	std::string kindName() const;
	const ConfigNode* member(const std::string& key) const;
};

// Reads and parses a TOML file; a missing file or a syntax error throws wb::InputError
// ("scene.toml:3:7: expected value, saw '\n'").
ConfigNode readConfigFile(const std::string& path);
// Parses TOML text; `name` stands for the file in messages.
ConfigNode parseConfigText(const std::string& text, const std::string& name);

// A table being read: typed getters that name the key, its place and the accepted range in every
// error, and a record of the keys read so that finish() can refuse the rest.
class ConfigTable
{
public:
	// `context` names the table in messages: "[plate]", "[[building]] 2", "top level".
	ConfigTable(const ConfigNode& table, std::string context);

	bool has(const std::string& key) const;
	// The raw node (marks the key as read), or nullptr when absent.
	const ConfigNode* node(const std::string& key);

	// A finite number in [lo, hi] (closed bounds; pass +-infinity for none); `unit` goes into the
	// message ("m", "kg"). The key must be present.
	double number(const std::string& key, double lo, double hi, const char* unit = "");
	// Same, `fallback` when the key is absent (the fallback is not range-checked).
	double number(const std::string& key, double fallback, double lo, double hi, const char* unit = "");
	// A whole number in [lo, hi].
	long long integer(const std::string& key, long long fallback, long long lo, long long hi);
	std::string string(const std::string& key, const std::string& fallback);
	// One of `choices`, or an error listing them; `fallback` when the key is absent (not checked).
	std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices);
	bool boolean(const std::string& key, bool fallback);
	// An array of exactly `count` numbers (count 0: any length >= 1), each in [lo, hi].
	std::vector<double> numbers(const std::string& key, std::size_t count, double lo, double hi, const char* unit = "");
	// A sub-table (marks the key as read), or nullptr when absent; an error when it is not a table.
	const ConfigNode* table(const std::string& key);
	// An array of tables (`[[building]]`); empty when absent.
	std::vector<const ConfigNode*> tables(const std::string& key);

	// Throws on the first key that no getter asked for, listing the known ones.
	void finish() const;
	// Keys read so far (the known keys of finish()'s message are these plus `alsoKnown`).
	void alsoKnown(const std::vector<std::string>& keys);

	const std::string& context() const { return m_context; }
	const ConfigNode& source() const { return m_table; }

	// "alpha0 = 95 in [plate] (scene.toml:4)": the key, its value and its place, for messages.
	std::string describe(const std::string& key) const;

private:
	const ConfigNode& required(const std::string& key, ConfigNode::Kind kind);
	[[noreturn]] void fail(const ConfigNode& at, const std::string& message) const;

	const ConfigNode& m_table;
	std::string m_context;
	std::set<std::string> m_read;
};

}  // namespace wb::config

#endif
