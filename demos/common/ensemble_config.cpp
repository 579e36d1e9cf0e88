#include "ensemble_config.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "cli.h"
#include "flight_options.h"
#include "windborne/errors.h"

namespace wb {

namespace {

using config::ConfigNode;
using config::ConfigTable;

// options that are not ensemble keys
const std::set<std::string> kNotEnsembleKeys = {"every", "out_dir", "vtk_every", "snapshot_every", "checkpoint_every",
                                                "restart", "threads"};

std::string keyOf(const OptionInfo& o)
{
	std::string k = o.name;
	std::replace(k.begin(), k.end(), '-', '_');
	return k;
}

std::string lower(std::string s)
{
	std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
	return s;
}

[[noreturn]] void fail(const ConfigNode& at, const std::string& message) { throw InputError(at.where() + ": " + message); }

// the numbers of a distribution's array
std::vector<double> numberList(const ConfigNode& a, const std::string& key, const std::string& kind)
{
	if (a.kind != ConfigNode::Kind::Array) fail(a, key + " = {" + kind + " = ...}: must be an array, not " + a.kindName());
	std::vector<double> v;
	for (const ConfigNode& x : a.items) {
		if (x.kind != ConfigNode::Kind::Number)
			fail(x, key + " = {" + kind + " = [...]}: every element must be a number, not " + x.kindName());
		v.push_back(x.number);
	}
	return v;
}

// A number or a one-key inline table; `integer` accepts only whole numbers (fixed or a choice).
Distribution numberDistribution(const ConfigNode& n, const std::string& key, bool integer)
{
	if (n.kind == ConfigNode::Kind::Number) {
		if (integer && !n.isInteger) fail(n, key + " = " + formatNumber(n.number) + " is out of range: must be a whole number");
		return Distribution::fixed(n.number);
	}
	const std::string forms = integer ? "a whole number or {choice = [...]}"
	                                  : "a number or a table {uniform = [lo, hi]}, {normal = [mean, sd]}, "
	                                    "{lognormal = [mu, sigma]} or {choice = [...]}";
	if (n.kind != ConfigNode::Kind::Table || n.members.size() != 1)
		fail(n, key + " is " + n.kindName() + (n.kind == ConfigNode::Kind::Table ? " of " + std::to_string(n.members.size()) + " keys" : "") +
		            ": must be " + forms);
	const std::string& kind = n.members[0].first;
	const ConfigNode& a = n.members[0].second;
	try {
		if (kind == "choice") {
			const std::vector<double> v = numberList(a, key, kind);
			if (integer)
				for (const ConfigNode& x : a.items)
					if (!x.isInteger) fail(x, key + " = {choice = [...]}: " + formatNumber(x.number) + " is out of range: must be a whole number");
			return Distribution::choice(key, v);
		}
		if (!integer && (kind == "uniform" || kind == "normal" || kind == "lognormal")) {
			const std::vector<double> v = numberList(a, key, kind);
			if (v.size() != 2)
				fail(a, key + " = {" + kind + " = [...]}: must have 2 numbers, not " + std::to_string(v.size()));
			if (kind == "uniform") return Distribution::uniform(key, v[0], v[1]);
			if (kind == "normal") return Distribution::normal(key, v[0], v[1]);
			return Distribution::lognormal(key, v[0], v[1]);
		}
	} catch (const InputError& e) {
		const std::string m = e.what();
		if (m.rfind(a.file, 0) == 0 && !a.file.empty()) throw;
		fail(a, m);
	}
	fail(n, key + " = {" + kind + " = ...}: unknown distribution '" + kind + "': must be " + forms);
}

// The whole support of d must lie in the option's range.
void requireSupportIn(const ConfigNode& n, const std::string& key, const Distribution& d, const Range& range, const std::string& unit)
{
	for (double v : {d.lowest(), d.highest()})
		if (!range.contains(v)) {
			const std::string u = unit.empty() ? "" : " " + unit;
			if (d.kind() == Distribution::Kind::Fixed) fail(n, key + " = " + formatNumber(v) + u + " is out of range: " + range.describe(unit));
			fail(n, key + " = " + d.describe() + " reaches " + formatNumber(v) + u + (d.kind() == Distribution::Kind::Normal || d.kind() == Distribution::Kind::Lognormal ? " (8.57 sd, the largest sample)" : "") +
			            ", out of range: " + range.describe(unit));
		}
}

// Reads the keys of the flight options from the table into e.
class ConfigReader : public OptionVisitor {
public:
	ConfigReader(ConfigTable& t, EnsembleConfig& e) : m_t(t), m_e(e) {}

	void number(const OptionInfo& o, double& value, const Range& range) override
	{
		const ConfigNode* n = find(o);
		if (!n) return;
		const Distribution d = numberDistribution(*n, keyOf(o), false);
		requireSupportIn(*n, keyOf(o), d, range, o.unit);
		if (!d.varies()) value = d.lowest();
		add(o, keyOf(o), d, o.unit);
	}
	void integer(const OptionInfo& o, long& value, long lo, long hi) override
	{
		const ConfigNode* n = find(o);
		if (!n) return;
		const Distribution d = numberDistribution(*n, keyOf(o), true);
		requireSupportIn(*n, keyOf(o), d, Range::closed(double(lo), double(hi)), "");
		if (!d.varies()) value = long(d.lowest());
		add(o, keyOf(o), d, "");
	}
	void choice(const OptionInfo& o, std::string& value, const std::vector<std::string>& allowed) override
	{
		const ConfigNode* n = find(o);
		if (!n) return;
		const std::string key = keyOf(o);
		Distribution d = Distribution::fixedText("");
		if (n->kind == ConfigNode::Kind::String) d = Distribution::fixedText(n->text);
		else if (n->kind == ConfigNode::Kind::Table && n->members.size() == 1 && n->members[0].first == "choice" &&
		         n->members[0].second.kind == ConfigNode::Kind::Array) {
			std::vector<std::string> v;
			for (const ConfigNode& x : n->members[0].second.items) {
				if (x.kind != ConfigNode::Kind::String) fail(x, key + " = {choice = [...]}: every element must be a string, not " + x.kindName());
				v.push_back(x.text);
			}
			try {
				d = Distribution::choiceText(key, v);
			} catch (const InputError& e) {
				fail(*n, e.what());
			}
		} else
			fail(*n, key + " is " + n->kindName() + ": must be a string or {choice = [\"...\", ...]}, each " + choiceList(allowed));
		for (const std::string& s : d.texts())
			if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
				fail(*n, key + " = '" + s + "' is not accepted: must be " + choiceList(allowed));
		if (!d.varies()) value = d.texts()[0];
		add(o, key, d, "");
	}
	void inputFile(const OptionInfo& o, std::string& path) override
	{
		const ConfigNode* n = find(o);
		if (!n) return;
		if (n->kind != ConfigNode::Kind::String) fail(*n, keyOf(o) + " is " + n->kindName() + ": must be a file name (a string)");
		try {
			checkInputFile(o, n->text);
		} catch (const InputError& e) {
			fail(*n, std::string(e.what()).substr(2));
		}
		path = n->text;
		add(o, keyOf(o), Distribution::fixedText(path), "");
	}
	void text(const OptionInfo& o, std::string& value) override
	{
		const ConfigNode* n = find(o);
		if (!n) return;
		if (n->kind != ConfigNode::Kind::String) fail(*n, keyOf(o) + " is " + n->kindName() + ": must be a string");
		value = n->text;
		add(o, keyOf(o), Distribution::fixedText(value), "");
	}
	void flag(const OptionInfo& o, bool& value) override
	{
		const ConfigNode* n = find(o);
		if (!n) return;
		if (n->kind != ConfigNode::Kind::Boolean) fail(*n, keyOf(o) + " is " + n->kindName() + ": must be true or false");
		value = n->flag;
		add(o, keyOf(o), Distribution::fixed(value ? 1 : 0), "");
	}
	void vector(const OptionInfo& o, double* values, int n, const Range& component) override
	{
		const ConfigNode* a = find(o);
		if (!a) return;
		if (a->kind != ConfigNode::Kind::Array || a->items.size() != std::size_t(n))
			fail(*a, keyOf(o) + " is " + a->kindName() + (a->kind == ConfigNode::Kind::Array ? " of " + std::to_string(a->items.size()) + " elements" : "") + ": must be an array of " + std::to_string(n) + " numbers or distributions (" +
			             o.metavar + ")");
		const std::vector<std::string> names = componentNames(o, n);
		for (int k = 0; k < n; ++k) {
			const ConfigNode& x = a->items[std::size_t(k)];
			const std::string key = keyOf(o) + "_" + lower(names[std::size_t(k)]);
			const Distribution d = numberDistribution(x, key, false);
			requireSupportIn(x, key, d, component, o.unit);
			if (!d.varies()) values[k] = d.lowest();
			add(o, key, d, o.unit);
		}
	}

private:
	const ConfigNode* find(const OptionInfo& o)
	{
		const std::string key = keyOf(o);
		if (kNotEnsembleKeys.count(key)) return nullptr;
		return m_t.node(key);
	}
	void add(const OptionInfo&, const std::string& key, const Distribution& d, const std::string& unit)
	{
		m_e.inputs.push_back({key, d, unit});
	}
	ConfigTable& m_t;
	EnsembleConfig& m_e;
};

// Sets the sampled inputs of one flight on its configuration.
class SampleSetter : public OptionVisitor {
public:
	SampleSetter(const EnsembleConfig& e, long index, std::vector<std::string>& values)
		: m_e(e), m_index(index), m_values(values)
	{
	}
	void number(const OptionInfo& o, double& value, const Range&) override { set(keyOf(o), value); }
	void integer(const OptionInfo& o, long& value, long, long) override
	{
		double v = double(value);
		if (set(keyOf(o), v)) value = long(v);
	}
	void choice(const OptionInfo& o, std::string& value, const std::vector<std::string>&) override
	{
		const EnsembleVariable* var = find(keyOf(o));
		if (!var) return;
		SampleStream s(m_e.seed, std::uint64_t(m_index), var->key);
		value = var->dist.sampleText(s);
		record(var, value);
	}
	void inputFile(const OptionInfo&, std::string&) override {}
	void text(const OptionInfo&, std::string&) override {}
	void flag(const OptionInfo&, bool&) override {}
	void vector(const OptionInfo& o, double* values, int n, const Range&) override
	{
		const std::vector<std::string> names = componentNames(o, n);
		for (int k = 0; k < n; ++k) set(keyOf(o) + "_" + lower(names[std::size_t(k)]), values[k]);
	}
	// a variable that is not an option (density, x0, z0)
	bool set(const std::string& key, double& value)
	{
		const EnsembleVariable* var = find(key);
		if (!var) return false;
		SampleStream s(m_e.seed, std::uint64_t(m_index), var->key);
		value = var->dist.sample(s);
		record(var, formatNumber(value));
		return true;
	}

private:
	const EnsembleVariable* find(const std::string& key) const
	{
		for (const EnsembleVariable& v : m_e.inputs)
			if (v.key == key && v.dist.varies()) return &v;
		return nullptr;
	}
	void record(const EnsembleVariable* var, const std::string& text)
	{
		const std::vector<const EnsembleVariable*> s = m_e.sampled();
		const std::size_t k = std::size_t(std::find(s.begin(), s.end(), var) - s.begin());
		m_values[k] = text;
	}
	const EnsembleConfig& m_e;
	long m_index;
	std::vector<std::string>& m_values;
};

// The summary keys of the options that are sampled.
class SampledKeys : public OptionVisitor {
public:
	SampledKeys(const EnsembleConfig& e, std::set<std::string>& keys) : m_e(e), m_keys(keys) {}
	void number(const OptionInfo& o, double&, const Range&) override { note(o, keyOf(o)); }
	void integer(const OptionInfo& o, long&, long, long) override { note(o, keyOf(o)); }
	void choice(const OptionInfo& o, std::string&, const std::vector<std::string>&) override { note(o, keyOf(o)); }
	void inputFile(const OptionInfo&, std::string&) override {}
	void text(const OptionInfo&, std::string&) override {}
	void flag(const OptionInfo&, bool&) override {}
	void vector(const OptionInfo& o, double*, int n, const Range&) override
	{
		const std::vector<std::string> names = componentNames(o, n);
		for (int k = 0; k < n; ++k) note(o, keyOf(o) + "_" + lower(names[std::size_t(k)]));
	}

private:
	void note(const OptionInfo& o, const std::string& key)
	{
		for (const EnsembleVariable* v : m_e.sampled())
			if (v->key == key) m_keys.insert(o.key);
	}
	const EnsembleConfig& m_e;
	std::set<std::string>& m_keys;
};

}  // namespace

Json fixedFlightInputs(const EnsembleConfig& e)
{
	std::set<std::string> sampled;
	FlightConfig copy = e.base;
	SampledKeys keys(e, sampled);
	visitFlightOptions(keys, copy);
	if (e.useDensity) sampled.insert("mass");
	const Json all = flightInputs(e.base);
	Json out = Json::object();
	for (const auto& kv : all.members())
		if (!sampled.count(kv.first)) out.set(kv.first, kv.second);
	return out;
}

std::vector<const EnsembleVariable*> EnsembleConfig::sampled() const
{
	std::vector<const EnsembleVariable*> v;
	for (const EnsembleVariable& x : inputs)
		if (x.dist.varies()) v.push_back(&x);
	return v;
}

std::string EnsembleConfig::fingerprint() const
{
	std::string text = flightInputs(base).dump(0);
	for (const EnsembleVariable& v : inputs) text += "\n" + v.key + "=" + v.dist.describe();
	text += "\ncoefficients=" + coefficientsFingerprint(base) + "\nseed=" + std::to_string(seed);
	char hex[17];
	std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
	return hex;
}

EnsembleConfig parseEnsembleConfig(const ConfigNode& root)
{
	EnsembleConfig e;
	e.base.model = "qs3d";
	ConfigTable t(root, "top level");
	ConfigReader reader(t, e);
	visitFlightOptions(reader, e.base);
	// ensemble keys
	auto extra = [&](const char* key, const Range& range, const char* unit) {
		const ConfigNode* n = t.node(key);
		if (!n) return;
		const Distribution d = numberDistribution(*n, key, false);
		requireSupportIn(*n, key, d, range, unit);
		e.inputs.push_back({key, d, unit});
	};
	extra("density", Range::positive(), "kg/m^3");
	extra("x0", Range::any(), "m");
	extra("z0", Range::any(), "m");
	e.flights = long(t.integer("flights", e.flights, 1, 1000000000LL));
	e.seed = std::uint64_t(t.integer("seed", 1, 0, 9007199254740992LL));
	t.finish();
	if (t.has("density")) {
		if (t.has("mass"))
			fail(*root.member("density"), "density and mass are both given: the mass is density x volume, give one of them");
		e.useDensity = true;
	}
	return e;
}

EnsembleConfig readEnsembleConfig(const std::string& path) { return parseEnsembleConfig(config::readConfigFile(path)); }

EnsembleFlight sampleFlight(const EnsembleConfig& e, long index)
{
	EnsembleFlight f;
	f.config = e.base;
	f.values.resize(e.sampled().size());
	SampleSetter setter(e, index, f.values);
	visitFlightOptions(setter, f.config);
	// the mass from the density and this flight's volume
	if (e.useDensity) {
		double density = 0;
		if (!setter.set("density", density))
			for (const EnsembleVariable& v : e.inputs)
				if (v.key == "density") density = v.dist.lowest();
		f.config.mass = density * flightShape(f.config).volume();
	}
	// each coupled flight runs on one thread
	if (f.config.model == "cfd") f.config.cfd.threads = 1;
	setter.set("x0", f.x0);
	setter.set("z0", f.z0);
	for (const EnsembleVariable& v : e.inputs) {
		if (v.dist.varies()) continue;
		if (v.key == "x0") f.x0 = v.dist.lowest();
		if (v.key == "z0") f.z0 = v.dist.lowest();
	}
	try {
		validateFlightConfig(f.config);
	} catch (const InputError& err) {
		throw InputError("flight " + std::to_string(index) + " (seed " + std::to_string(e.seed) + "): " + err.what());
	}
	return f;
}

}  // namespace wb
