#include "json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "windborne/errors.h"

namespace wb {

std::string jsonNumber(double v)
{
	if (!std::isfinite(v))
		throw InputError(std::string("JSON number = ") + (std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf")) +
		                 " is not accepted: must be finite");
	if (v == 0) return std::signbit(v) ? "-0" : "0";
	char buf[48];
	// shortest of %.1g .. %.17g that reads back exactly
	int p = 1;
	for (; p <= 17; ++p) {
		std::snprintf(buf, sizeof buf, "%.*g", p, v);
		if (std::strtod(buf, nullptr) == v) break;
	}
	// no exponent for moderate magnitudes (180, not 1.8e+02)
	const double a = std::fabs(v);
	if (a >= 1 && a < 1e16) {
		const int intDigits = static_cast<int>(std::floor(std::log10(a))) + 1;
		if (intDigits > p) std::snprintf(buf, sizeof buf, "%.*g", intDigits, v);
	}
	return buf;
}

std::string jsonString(const std::string& s)
{
	std::string out = "\"";
	for (unsigned char c : s) {
		switch (c) {
		case '"': out += "\\\""; break;
		case '\\': out += "\\\\"; break;
		case '\n': out += "\\n"; break;
		case '\r': out += "\\r"; break;
		case '\t': out += "\\t"; break;
		case '\b': out += "\\b"; break;
		case '\f': out += "\\f"; break;
		default:
			if (c < 0x20) {
				char buf[8];
				std::snprintf(buf, sizeof buf, "\\u%04x", c);
				out += buf;
			} else {
				out += static_cast<char>(c);
			}
		}
	}
	return out + "\"";
}

Json::Json(bool b) : m_type(Type::Bool), m_bool(b) {}
Json::Json(double v) : m_type(Type::Number), m_number(v)
{
	jsonNumber(v);  // validates
}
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

Json& Json::set(const std::string& key, double value)
{
	if (!std::isfinite(value))
		throw InputError("JSON key '" + key + "' = " + (std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf")) +
		                 " is not accepted: must be finite");
	return set(key, Json(value));
}

Json& Json::push(Json value)
{
	expectType(m_type, Type::Array);
	m_elements.push_back(std::move(value));
	return *this;
}

void Json::dumpTo(std::string& out, int indent, int level) const
{
	const std::string nl = indent > 0 ? "\n" : "";
	const std::string pad = indent > 0 ? std::string(static_cast<std::size_t>(indent * (level + 1)), ' ') : "";
	const std::string padEnd = indent > 0 ? std::string(static_cast<std::size_t>(indent * level), ' ') : "";
	switch (m_type) {
	case Type::Null: out += "null"; break;
	case Type::Bool: out += m_bool ? "true" : "false"; break;
	case Type::Number: out += jsonNumber(m_number); break;
	case Type::String: out += jsonString(m_string); break;
	case Type::Array: {
		if (m_elements.empty()) {
			out += "[]";
			break;
		}
		// arrays of scalars stay on one line
		bool flat = true;
		for (const Json& e : m_elements) flat = flat && !e.isArray() && !e.isObject();
		out += "[";
		for (std::size_t i = 0; i < m_elements.size(); ++i) {
			if (i) out += flat ? ", " : ",";
			if (!flat) out += nl + pad;
			m_elements[i].dumpTo(out, indent, level + 1);
		}
		if (!flat) out += nl + padEnd;
		out += "]";
		break;
	}
	case Type::Object: {
		if (m_members.empty()) {
			out += "{}";
			break;
		}
		out += "{";
		for (std::size_t i = 0; i < m_members.size(); ++i) {
			if (i) out += ",";
			out += nl + pad + jsonString(m_members[i].first) + (indent > 0 ? ": " : ":");
			m_members[i].second.dumpTo(out, indent, level + 1);
		}
		out += nl + padEnd + "}";
		break;
	}
	}
}

std::string Json::dump(int indent) const
{
	std::string out;
	dumpTo(out, indent, 0);
	if (indent > 0) out += "\n";
	return out;
}

// ---- reader: recursive descent over RFC 8259 ----
namespace {

class Reader {
public:
	explicit Reader(const std::string& s) : m_s(s) {}

	Json document()
	{
		Json v = value(0);
		skipSpace();
		if (m_i != m_s.size()) fail("trailing characters");
		return v;
	}

private:
	[[noreturn]] void fail(const std::string& what) const
	{
		throw InputError("JSON parse error at offset " + std::to_string(m_i) + ": " + what);
	}

	void skipSpace()
	{
		while (m_i < m_s.size() && (m_s[m_i] == ' ' || m_s[m_i] == '\t' || m_s[m_i] == '\n' || m_s[m_i] == '\r')) ++m_i;
	}

	bool consume(const char* word)
	{
		std::size_t n = 0;
		while (word[n]) ++n;
		if (m_s.compare(m_i, n, word) == 0) {
			m_i += n;
			return true;
		}
		return false;
	}

	Json value(int depth)
	{
		if (depth > 256) fail("nesting too deep");
		skipSpace();
		if (m_i >= m_s.size()) fail("unexpected end");
		const char c = m_s[m_i];
		if (c == '{') return object(depth);
		if (c == '[') return array(depth);
		if (c == '"') return Json(string());
		if (consume("true")) return Json(true);
		if (consume("false")) return Json(false);
		if (consume("null")) return Json();
		return number();
	}

	Json object(int depth)
	{
		Json o = Json::object();
		++m_i;
		skipSpace();
		if (m_i < m_s.size() && m_s[m_i] == '}') {
			++m_i;
			return o;
		}
		for (;;) {
			skipSpace();
			if (m_i >= m_s.size() || m_s[m_i] != '"') fail("expected a key string");
			std::string key = string();
			if (o.has(key)) fail("duplicate key '" + key + "'");
			skipSpace();
			if (m_i >= m_s.size() || m_s[m_i] != ':') fail("expected ':'");
			++m_i;
			o.set(key, value(depth + 1));
			skipSpace();
			if (m_i < m_s.size() && m_s[m_i] == ',') {
				++m_i;
				continue;
			}
			if (m_i < m_s.size() && m_s[m_i] == '}') {
				++m_i;
				return o;
			}
			fail("expected ',' or '}'");
		}
	}

	Json array(int depth)
	{
		Json a = Json::array();
		++m_i;
		skipSpace();
		if (m_i < m_s.size() && m_s[m_i] == ']') {
			++m_i;
			return a;
		}
		for (;;) {
			a.push(value(depth + 1));
			skipSpace();
			if (m_i < m_s.size() && m_s[m_i] == ',') {
				++m_i;
				continue;
			}
			if (m_i < m_s.size() && m_s[m_i] == ']') {
				++m_i;
				return a;
			}
			fail("expected ',' or ']'");
		}
	}

	unsigned hex4()
	{
		if (m_i + 4 > m_s.size()) fail("short \\u escape");
		unsigned v = 0;
		for (int k = 0; k < 4; ++k) {
			const char h = m_s[m_i++];
			v <<= 4;
			if (h >= '0' && h <= '9') v |= static_cast<unsigned>(h - '0');
			else if (h >= 'a' && h <= 'f') v |= static_cast<unsigned>(h - 'a' + 10);
			else if (h >= 'A' && h <= 'F') v |= static_cast<unsigned>(h - 'A' + 10);
			else fail("bad hex digit in \\u escape");
		}
		return v;
	}

	static void utf8(std::string& out, unsigned cp)
	{
		if (cp < 0x80) out += static_cast<char>(cp);
		else if (cp < 0x800) {
			out += static_cast<char>(0xC0 | (cp >> 6));
			out += static_cast<char>(0x80 | (cp & 0x3F));
		} else if (cp < 0x10000) {
			out += static_cast<char>(0xE0 | (cp >> 12));
			out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
			out += static_cast<char>(0x80 | (cp & 0x3F));
		} else {
			out += static_cast<char>(0xF0 | (cp >> 18));
			out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
			out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
			out += static_cast<char>(0x80 | (cp & 0x3F));
		}
	}

	std::string string()
	{
		++m_i;  // opening quote
		std::string out;
		for (;;) {
			if (m_i >= m_s.size()) fail("unterminated string");
			const unsigned char c = static_cast<unsigned char>(m_s[m_i++]);
			if (c == '"') return out;
			if (c < 0x20) fail("control character in string");
			if (c != '\\') {
				out += static_cast<char>(c);
				continue;
			}
			if (m_i >= m_s.size()) fail("unterminated escape");
			const char e = m_s[m_i++];
			switch (e) {
			case '"': out += '"'; break;
			case '\\': out += '\\'; break;
			case '/': out += '/'; break;
			case 'b': out += '\b'; break;
			case 'f': out += '\f'; break;
			case 'n': out += '\n'; break;
			case 'r': out += '\r'; break;
			case 't': out += '\t'; break;
			case 'u': {
				unsigned cp = hex4();
				if (cp >= 0xD800 && cp < 0xDC00) {
					if (!consume("\\u")) fail("lone high surrogate");
					const unsigned lo = hex4();
					if (lo < 0xDC00 || lo >= 0xE000) fail("bad low surrogate");
					cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
				} else if (cp >= 0xDC00 && cp < 0xE000) {
					fail("lone low surrogate");
				}
				utf8(out, cp);
				break;
			}
			default: fail(std::string("bad escape \\") + e);
			}
		}
	}

	Json number()
	{
		// grammar: -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?
		const std::size_t start = m_i;
		auto digit = [&](std::size_t k) { return k < m_s.size() && m_s[k] >= '0' && m_s[k] <= '9'; };
		if (m_i < m_s.size() && m_s[m_i] == '-') ++m_i;
		if (!digit(m_i)) fail("expected a value");
		if (m_s[m_i] == '0') ++m_i;
		else while (digit(m_i)) ++m_i;
		if (m_i < m_s.size() && m_s[m_i] == '.') {
			++m_i;
			if (!digit(m_i)) fail("expected a digit after '.'");
			while (digit(m_i)) ++m_i;
		}
		if (m_i < m_s.size() && (m_s[m_i] == 'e' || m_s[m_i] == 'E')) {
			++m_i;
			if (m_i < m_s.size() && (m_s[m_i] == '+' || m_s[m_i] == '-')) ++m_i;
			if (!digit(m_i)) fail("expected a digit in the exponent");
			while (digit(m_i)) ++m_i;
		}
		const double v = std::strtod(m_s.substr(start, m_i - start).c_str(), nullptr);
		if (!std::isfinite(v)) fail("number out of range");
		return Json(v);
	}

	const std::string& m_s;
	std::size_t m_i = 0;
};

}  // namespace

Json parseJson(const std::string& text)
{
	return Reader(text).document();
}

}  // namespace wb
