// windborne demos: configuration files read with toml++ into ConfigNode trees (config_file.h).
#include "config_file.h"

#include <windborne/errors.h>

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace wb::config {

namespace {

std::string numberText(double value)
{
	std::ostringstream out;
	out.precision(17);
	out << value;
	return out.str();
}

ConfigNode convert(const toml::node& in, const std::string& file)
{
	ConfigNode out;
	out.file = file;
	out.line = static_cast<int>(in.source().begin.line);
	out.column = static_cast<int>(in.source().begin.column);
	switch (in.type())
	{
	case toml::node_type::table:
		out.kind = ConfigNode::Kind::Table;
		for (auto&& [key, value] : *in.as_table())
			out.members.emplace_back(std::string(key.str()), convert(value, file));
		break;
	case toml::node_type::array:
		out.kind = ConfigNode::Kind::Array;
		for (auto&& item : *in.as_array())
			out.items.push_back(convert(item, file));
		break;
	case toml::node_type::string:
		out.kind = ConfigNode::Kind::String;
		out.text = in.as_string()->get();
		break;
	case toml::node_type::integer:
		out.kind = ConfigNode::Kind::Number;
		out.number = static_cast<double>(in.as_integer()->get());
		out.isInteger = true;
		break;
	case toml::node_type::floating_point:
		out.kind = ConfigNode::Kind::Number;
		out.number = in.as_floating_point()->get();
		break;
	case toml::node_type::boolean:
		out.kind = ConfigNode::Kind::Boolean;
		out.flag = in.as_boolean()->get();
		break;
	default:
		throw InputError(out.where() + ": dates and times are not accepted in a windborne configuration");
	}
	return out;
}

}  // namespace

std::string ConfigNode::where() const
{
	return file + ":" + std::to_string(line);
}

std::string ConfigNode::kindName() const
{
	switch (kind)
	{
	case Kind::Number: return isInteger ? "an integer" : "a number";
	case Kind::String: return "a string";
	case Kind::Boolean: return "a boolean";
	case Kind::Array: return "an array";
	case Kind::Table: return "a table";
	}
	return "a value";
}

const ConfigNode* ConfigNode::member(const std::string& key) const
{
	for (const auto& [name, value] : members)
		if (name == key)
			return &value;
	return nullptr;
}

ConfigNode parseConfigText(const std::string& text, const std::string& name)
{
	try
	{
		const toml::table table = toml::parse(std::string_view(text), std::string_view(name));
		ConfigNode root = convert(table, name);
		root.line = 1;
		root.column = 1;
		return root;
	}
	catch (const toml::parse_error& error)
	{
		std::ostringstream message;
		message << name << ":" << error.source().begin.line << ":" << error.source().begin.column << ": "
		        << error.description();
		throw InputError(message.str());
	}
}

ConfigNode readConfigFile(const std::string& path)
{
	std::ifstream in(path, std::ios::binary);
	if (!in)
		throw InputError("config file '" + path + "' cannot be read");
	std::ostringstream text;
	text << in.rdbuf();
	return parseConfigText(text.str(), path);
}

ConfigTable::ConfigTable(const ConfigNode& table, std::string context) : m_table(table), m_context(std::move(context))
{
	if (table.kind != ConfigNode::Kind::Table)
		throw InputError(table.where() + ": " + m_context + " must be a table, not " + table.kindName());
}

bool ConfigTable::has(const std::string& key) const
{
	return m_table.member(key) != nullptr;
}

const ConfigNode* ConfigTable::node(const std::string& key)
{
	m_read.insert(key);
	return m_table.member(key);
}

void ConfigTable::fail(const ConfigNode& at, const std::string& message) const
{
	throw InputError(at.where() + ": " + message);
}

const ConfigNode& ConfigTable::required(const std::string& key, ConfigNode::Kind kind)
{
	const ConfigNode* value = node(key);
	if (!value)
		fail(m_table, "key '" + key + "' is missing in " + m_context);
	if (value->kind != kind)
	{
		ConfigNode want;
		want.kind = kind;
		fail(*value, key + " in " + m_context + " must be " + want.kindName() + ", not " + value->kindName());
	}
	return *value;
}

double ConfigTable::number(const std::string& key, double lo, double hi, const char* unit)
{
	const ConfigNode& value = required(key, ConfigNode::Kind::Number);
	const double x = value.number;
	if (!std::isfinite(x) || x < lo || x > hi)
	{
		std::string range;
		const std::string u = (unit && *unit) ? std::string(" ") + unit : std::string();
		if (std::isfinite(lo) && std::isfinite(hi))
			range = "must be in [" + numberText(lo) + ", " + numberText(hi) + "]" + u;
		else if (std::isfinite(lo))
			range = "must be >= " + numberText(lo) + u;
		else if (std::isfinite(hi))
			range = "must be <= " + numberText(hi) + u;
		else
			range = "must be finite";
		fail(value, key + " = " + numberText(x) + u + " in " + m_context + " is out of range: " + range);
	}
	return x;
}

double ConfigTable::number(const std::string& key, double fallback, double lo, double hi, const char* unit)
{
	if (!has(key))
	{
		m_read.insert(key);
		return fallback;
	}
	return number(key, lo, hi, unit);
}

long long ConfigTable::integer(const std::string& key, long long fallback, long long lo, long long hi)
{
	if (!has(key))
	{
		m_read.insert(key);
		return fallback;
	}
	const ConfigNode& value = required(key, ConfigNode::Kind::Number);
	if (!value.isInteger)
		fail(value, key + " = " + numberText(value.number) + " in " + m_context + " must be a whole number");
	const double x = value.number;
	if (x < static_cast<double>(lo) || x > static_cast<double>(hi))
		fail(value, key + " = " + numberText(x) + " in " + m_context + " is out of range: must be in [" +
		                std::to_string(lo) + ", " + std::to_string(hi) + "]");
	return static_cast<long long>(x);
}

std::string ConfigTable::string(const std::string& key, const std::string& fallback)
{
	if (!has(key))
	{
		m_read.insert(key);
		return fallback;
	}
	return required(key, ConfigNode::Kind::String).text;
}

std::string ConfigTable::choice(const std::string& key, const std::string& fallback,
                                const std::vector<std::string>& choices)
{
	const std::string value = string(key, fallback);
	// an absent key gives the fallback, which (as for the other getters) is not checked
	if (!has(key))
		return value;
	for (const auto& c : choices)
		if (c == value)
			return value;
	std::string list;
	for (const auto& c : choices)
		list += (list.empty() ? "" : ", ") + c;
	fail(*m_table.member(key), key + " = '" + value + "' in " + m_context + " is not one of: " + list);
}

bool ConfigTable::boolean(const std::string& key, bool fallback)
{
	if (!has(key))
	{
		m_read.insert(key);
		return fallback;
	}
	return required(key, ConfigNode::Kind::Boolean).flag;
}

std::vector<double> ConfigTable::numbers(const std::string& key, std::size_t count, double lo, double hi,
                                         const char* unit)
{
	const ConfigNode& value = required(key, ConfigNode::Kind::Array);
	if ((count > 0 && value.items.size() != count) || value.items.empty())
		fail(value, key + " in " + m_context + " must hold " +
		                (count > 0 ? std::to_string(count) : std::string("at least 1")) + " numbers, not " +
		                std::to_string(value.items.size()));
	std::vector<double> out;
	for (std::size_t i = 0; i < value.items.size(); ++i)
	{
		const ConfigNode& item = value.items[i];
		const std::string name = key + "[" + std::to_string(i) + "]";
		if (item.kind != ConfigNode::Kind::Number)
			fail(item, name + " in " + m_context + " must be a number, not " + item.kindName());
		ConfigNode one;
		one.kind = ConfigNode::Kind::Table;
		one.file = item.file;
		one.line = item.line;
		one.members.emplace_back(name, item);
		ConfigTable single(one, m_context);
		out.push_back(single.number(name, lo, hi, unit));
	}
	return out;
}

const ConfigNode* ConfigTable::table(const std::string& key)
{
	const ConfigNode* value = node(key);
	if (value && value->kind != ConfigNode::Kind::Table)
		fail(*value, key + " in " + m_context + " must be a table, not " + value->kindName());
	return value;
}

std::vector<const ConfigNode*> ConfigTable::tables(const std::string& key)
{
	std::vector<const ConfigNode*> out;
	const ConfigNode* value = node(key);
	if (!value)
		return out;
	if (value->kind == ConfigNode::Kind::Table)
	{
		out.push_back(value);
		return out;
	}
	if (value->kind != ConfigNode::Kind::Array)
		fail(*value, key + " in " + m_context + " must be an array of tables ([[" + key + "]]), not " +
		                 value->kindName());
	for (const auto& item : value->items)
	{
		if (item.kind != ConfigNode::Kind::Table)
			fail(item, key + " in " + m_context + " must be an array of tables, not of " + item.kindName() + "s");
		out.push_back(&item);
	}
	return out;
}

void ConfigTable::alsoKnown(const std::vector<std::string>& keys)
{
	m_read.insert(keys.begin(), keys.end());
}

void ConfigTable::finish() const
{
	for (const auto& [key, value] : m_table.members)
	{
		if (m_read.count(key))
			continue;
		std::string known;
		for (const auto& k : m_read)
			known += (known.empty() ? "" : ", ") + k;
		fail(value, "unknown key '" + key + "' in " + m_context +
		                (known.empty() ? std::string(": this table takes no keys") : ": known keys are " + known));
	}
}

std::string ConfigTable::describe(const std::string& key) const
{
	const ConfigNode* value = m_table.member(key);
	if (!value)
		return key + " in " + m_context;
	std::string shown = value->kind == ConfigNode::Kind::Number   ? numberText(value->number)
	                    : value->kind == ConfigNode::Kind::String ? "'" + value->text + "'"
	                                                              : value->kindName();
	return key + " = " + shown + " in " + m_context + " (" + value->where() + ")";
}

}  // namespace wb::config
