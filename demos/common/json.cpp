#include "json.h"

#include <cmath>
#include <cstdint>
#include <set>

#include <nlohmann/json.hpp>

#include "windborne/errors.h"

namespace wb {

namespace {

using Ordered = nlohmann::ordered_json;

// a number as nlohmann writes it: integral values below 2^53 as integers ("180", not "180.0"),
// others as the shortest text that reads back to the same double; NaN and infinities as null
Ordered toNlohmann(double v)
{
	if (!std::isfinite(v)) return Ordered(nullptr);
	if (v == std::floor(v) && std::fabs(v) < 9007199254740992.0 && !(v == 0 && std::signbit(v)))
		return Ordered(static_cast<std::int64_t>(v));
	return Ordered(v);
}

Ordered toNlohmann(const Json& j)
{
	switch (j.type()) {
	case Json::Type::Null: return Ordered(nullptr);
	case Json::Type::Bool: return Ordered(j.asBool());
	case Json::Type::Number: return toNlohmann(j.asNumber());
	case Json::Type::String: return Ordered(j.asString());
	case Json::Type::Array: {
		Ordered a = Ordered::array();
		for (const Json& e : j.elements()) a.push_back(toNlohmann(e));
		return a;
	}
	case Json::Type::Object: {
		Ordered o = Ordered::object();
		for (const auto& m : j.members()) o[m.first] = toNlohmann(m.second);
		return o;
	}
	}
	return Ordered(nullptr);
}

Json fromNlohmann(const Ordered& n)
{
	switch (n.type()) {
	case nlohmann::json::value_t::null: return Json();
	case nlohmann::json::value_t::boolean: return Json(n.get<bool>());
	case nlohmann::json::value_t::number_integer:
	case nlohmann::json::value_t::number_unsigned:
	case nlohmann::json::value_t::number_float: return Json(n.get<double>());
	case nlohmann::json::value_t::string: return Json(n.get<std::string>());
	case nlohmann::json::value_t::array: {
		Json a = Json::array();
		for (const Ordered& e : n) a.push(fromNlohmann(e));
		return a;
	}
	case nlohmann::json::value_t::object: {
		Json o = Json::object();
		for (auto it = n.begin(); it != n.end(); ++it) o.set(it.key(), fromNlohmann(it.value()));
		return o;
	}
	default: break;
	}
	throw InputError("JSON value of an unsupported kind (binary)");
}

// serialises with nlohmann; invalid UTF-8 in a string is replaced (U+FFFD), never an exception
std::string dumpText(const Ordered& n, int indent)
{
	return n.dump(indent > 0 ? indent : -1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

std::string jsonNumber(double v) { return dumpText(toNlohmann(v), -1); }

std::string jsonString(const std::string& s) { return dumpText(Ordered(s), -1); }

Json::Json(bool b) : m_type(Type::Bool), m_bool(b) {}
Json::Json(double v) : m_type(std::isfinite(v) ? Type::Number : Type::Null), m_number(std::isfinite(v) ? v : 0.0) {}
Json::Json(int v) : m_type(Type::Number), m_number(v) {}
Json::Json(long v) : m_type(Type::Number), m_number(static_cast<double>(v)) {}
Json::Json(long long v) : m_type(Type::Number), m_number(static_cast<double>(v)) {}
Json::Json(unsigned v) : m_type(Type::Number), m_number(v) {}
Json::Json(unsigned long v) : m_type(Type::Number), m_number(static_cast<double>(v)) {}
Json::Json(unsigned long long v) : m_type(Type::Number), m_number(static_cast<double>(v)) {}
Json::Json(const char* s) : m_type(Type::String), m_string(s) {}
Json::Json(std::string s) : m_type(Type::String), m_string(std::move(s)) {}

Json Json::array()
{
	Json j;
	j.m_type = Type::Array;
	return j;
}

Json Json::object()
{
	Json j;
	j.m_type = Type::Object;
	return j;
}

static const char* typeName(Json::Type t)
{
	switch (t) {
	case Json::Type::Null: return "null";
	case Json::Type::Bool: return "bool";
	case Json::Type::Number: return "number";
	case Json::Type::String: return "string";
	case Json::Type::Array: return "array";
	case Json::Type::Object: return "object";
	}
	return "?";
}

static void expectType(Json::Type have, Json::Type want)
{
	if (have != want) throw InputError(std::string("JSON value is a ") + typeName(have) + ", expected a " + typeName(want));
}

bool Json::asBool() const
{
	expectType(m_type, Type::Bool);
	return m_bool;
}

double Json::asNumber() const
{
	expectType(m_type, Type::Number);
	return m_number;
}

const std::string& Json::asString() const
{
	expectType(m_type, Type::String);
	return m_string;
}

std::size_t Json::size() const
{
	if (m_type == Type::Array) return m_elements.size();
	if (m_type == Type::Object) return m_members.size();
	throw InputError(std::string("JSON value is a ") + typeName(m_type) + ", expected an array or object");
}

const Json& Json::operator[](std::size_t i) const
{
	expectType(m_type, Type::Array);
	if (i >= m_elements.size())
		throw InputError("JSON array index " + std::to_string(i) + " is out of range: size is " +
		                 std::to_string(m_elements.size()));
	return m_elements[i];
}

const Json& Json::operator[](const std::string& key) const
{
	expectType(m_type, Type::Object);
	for (const auto& m : m_members)
		if (m.first == key) return m.second;
	throw InputError("JSON object has no key '" + key + "'");
}

bool Json::has(const std::string& key) const
{
	if (m_type != Type::Object) return false;
	for (const auto& m : m_members)
		if (m.first == key) return true;
	return false;
}

const std::vector<std::pair<std::string, Json>>& Json::members() const
{
	expectType(m_type, Type::Object);
	return m_members;
}

const std::vector<Json>& Json::elements() const
{
	expectType(m_type, Type::Array);
	return m_elements;
}

Json& Json::set(const std::string& key, Json value)
{
	expectType(m_type, Type::Object);
	for (auto& m : m_members)
		if (m.first == key) {
			m.second = std::move(value);
			return *this;
		}
	m_members.emplace_back(key, std::move(value));
	return *this;
}

Json& Json::set(const std::string& key, double value) { return set(key, Json(value)); }

Json& Json::push(Json value)
{
	expectType(m_type, Type::Array);
	m_elements.push_back(std::move(value));
	return *this;
}

std::string Json::dump(int indent) const
{
	return dumpText(toNlohmann(*this), indent) + (indent > 0 ? "\n" : "");
}

Json parseJson(const std::string& text)
{
	// nlohmann keeps the last of duplicate keys; a document with duplicates is refused instead
	std::vector<std::set<std::string>> keys;
	auto refuseDuplicates = [&keys](int, nlohmann::json::parse_event_t event, Ordered& parsed) {
		if (event == nlohmann::json::parse_event_t::object_start) keys.emplace_back();
		else if (event == nlohmann::json::parse_event_t::object_end) keys.pop_back();
		else if (event == nlohmann::json::parse_event_t::key && !keys.back().insert(parsed.get<std::string>()).second)
			throw InputError("JSON parse error: key '" + parsed.get<std::string>() + "' appears twice in an object");
		return true;
	};
	try {
		return fromNlohmann(Ordered::parse(text, refuseDuplicates));
	} catch (const nlohmann::json::parse_error& e) {
		throw InputError(std::string("JSON parse error at offset ") + std::to_string(e.byte) + ": " + e.what());
	}
}

}  // namespace wb
