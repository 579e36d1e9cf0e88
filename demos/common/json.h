// windborne demos: a small JSON value type; nlohmann/json writes and reads the text
// (third_party_notes/nlohmann_json.md).
//
// Numbers are written with round-trip precision: integral values below 2^53 as integers, others
// as the shortest text that reads back to the same double. NaN and infinities are written as null
// (JSON has no spelling for them; docs/output-formats.md). Object keys keep their insertion order.
// Strings are escaped as nlohmann does (", \, control characters; invalid UTF-8 is replaced by
// U+FFFD). The reader accepts RFC 8259 JSON and refuses duplicate keys.
#ifndef WINDBORNE_DEMOS_JSON_H
#define WINDBORNE_DEMOS_JSON_H

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace wb {

class Json {
public:
	enum class Type { Null, Bool, Number, String, Array, Object };

	Json() = default;                        // null
	Json(std::nullptr_t) {}                  // null
	Json(bool b);
	Json(double v);                          // null if not finite
	Json(int v);
	Json(long v);
	Json(long long v);
	Json(unsigned v);
	Json(unsigned long v);
	Json(unsigned long long v);
	Json(const char* s);
	Json(std::string s);

	static Json array();
	static Json object();

	Type type() const { return m_type; }
	bool isNull() const { return m_type == Type::Null; }
	bool isBool() const { return m_type == Type::Bool; }
	bool isNumber() const { return m_type == Type::Number; }
	bool isString() const { return m_type == Type::String; }
	bool isArray() const { return m_type == Type::Array; }
	bool isObject() const { return m_type == Type::Object; }

	// Accessors; throw InputError on a type mismatch or a missing key.
	bool asBool() const;
	double asNumber() const;
	const std::string& asString() const;
	std::size_t size() const;                     // array or object
	const Json& operator[](std::size_t i) const;  // array element
	const Json& operator[](const std::string& key) const;  // object member
	bool has(const std::string& key) const;
	const std::vector<std::pair<std::string, Json>>& members() const;
	const std::vector<Json>& elements() const;

	// Builders. set() replaces an existing key; a non-finite double is set as null.
	Json& set(const std::string& key, Json value);
	Json& set(const std::string& key, double value);
	Json& push(Json value);

	// Serialises; indent > 0 pretty-prints with that many spaces per level.
	std::string dump(int indent = 2) const;

private:
	Type m_type = Type::Null;
	bool m_bool = false;
	double m_number = 0;
	std::string m_string;
	std::vector<Json> m_elements;
	std::vector<std::pair<std::string, Json>> m_members;
};

// The shortest decimal text that reads back to exactly v ("180", "0.1", "1e+20"); "null" if v is
// not finite.
std::string jsonNumber(double v);
// Quotes and escapes s (", \, control characters as \uXXXX).
std::string jsonString(const std::string& s);

// Parses a complete JSON document; throws InputError naming the offset of the first error.
Json parseJson(const std::string& text);

}  // namespace wb

#endif
