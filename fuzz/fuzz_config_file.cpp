// libFuzzer target: the configuration reader (demos/common/config_file.h) on arbitrary text:
// parseConfigText, then every getter of ConfigTable on the top-level keys and finish(). Bad input
// must be a wb::InputError; anything else (a crash, another exception) is a finding.
#include "config_file.h"

#include "windborne/errors.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

namespace {

// reads `key` with each getter in turn; each may refuse the value
void readEveryWay(wb::config::ConfigTable& t, const std::string& key)
{
	const double inf = std::numeric_limits<double>::infinity();
	auto attempt = [](auto&& f) {
		try
		{
			f();
		}
		catch (const wb::InputError&)
		{
		}
	};
	attempt([&] { t.number(key, 0.0, -inf, inf, "m"); });
	attempt([&] { t.number(key, 0.0, 1.0); });
	attempt([&] { t.integer(key, 0, -1000, 1000); });
	attempt([&] { t.string(key, ""); });
	attempt([&] { t.choice(key, "a", {"a", "b"}); });
	attempt([&] { t.boolean(key, false); });
	attempt([&] { t.numbers(key, 0, -inf, inf); });
	attempt([&] { t.numbers(key, 3, 0.0, 1.0); });
	attempt([&] { t.describe(key); });
	attempt([&] {
		if (const wb::config::ConfigNode* sub = t.table(key))
		{
			wb::config::ConfigTable inner(*sub, "[" + key + "]");
			inner.finish();
		}
	});
	attempt([&] {
		for (const wb::config::ConfigNode* n : t.tables(key))
			wb::config::ConfigTable(*n, "[[" + key + "]]").finish();
	});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
	const std::string text(reinterpret_cast<const char*>(data), size);
	try
	{
		const wb::config::ConfigNode root = wb::config::parseConfigText(text, "fuzz.toml");
		wb::config::ConfigTable t(root, "top level");
		for (const char* key : {"a", "b", "plate", "building", "wind", "mass", "size"})
			readEveryWay(t, key);
		t.finish();
	}
	catch (const wb::InputError&)
	{
	}
	return 0;
}
