#include "distributions.h"

#include <algorithm>
#include <cmath>

#include "cli.h"
#include "windborne/errors.h"

namespace wb {

std::uint64_t mix64(std::uint64_t x)
{
	x += 0x9e3779b97f4a7c15ULL;
	x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
	x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
	return x ^ (x >> 31);
}

std::uint64_t fnv1a64(const std::string& text)
{
	std::uint64_t h = 0xcbf29ce484222325ULL;
	for (unsigned char ch : text) {
		h ^= ch;
		h *= 0x100000001b3ULL;
	}
	return h;
}

SampleStream::SampleStream(std::uint64_t seed, std::uint64_t flight, const std::string& variable)
	: m_engine(mix64(mix64(mix64(seed) ^ flight) ^ fnv1a64(variable)))
{
}

double SampleStream::uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }

double SampleStream::normal()
{
	// Box-Muller, the cosine branch only: one normal per pair of draws
	const double u1 = 1.0 - uniform(), u2 = uniform();
	return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

namespace {

std::string list(const std::vector<double>& v)
{
	std::string s;
	for (double x : v) s += (s.empty() ? "" : ", ") + formatNumber(x);
	return "[" + s + "]";
}

std::string textList(const std::vector<std::string>& v)
{
	std::string s;
	for (const std::string& x : v) s += (s.empty() ? "" : ", ") + ("'" + x + "'");
	return "[" + s + "]";
}

void requireFiniteParameters(const std::string& key, const char* kind, const std::vector<double>& p)
{
	for (double x : p)
		if (!std::isfinite(x))
			throw InputError(key + " = {" + kind + " = " + list(p) + "}: parameters must be finite numbers");
}

}  // namespace

Distribution Distribution::fixed(double value)
{
	if (!std::isfinite(value)) throw InputError("a fixed value must be a finite number");
	Distribution d;
	d.m_numbers = {value};
	return d;
}

Distribution Distribution::fixedText(const std::string& value)
{
	Distribution d;
	d.m_text = true;
	d.m_texts = {value};
	return d;
}

Distribution Distribution::uniform(const std::string& key, double lo, double hi)
{
	requireFiniteParameters(key, "uniform", {lo, hi});
	if (lo > hi)
		throw InputError(key + " = {uniform = " + list({lo, hi}) + "}: lo = " + formatNumber(lo) +
		                 " is out of range: must be <= hi = " + formatNumber(hi));
	Distribution d;
	d.m_kind = Kind::Uniform;
	d.m_numbers = {lo, hi};
	return d;
}

Distribution Distribution::normal(const std::string& key, double mean, double sd)
{
	requireFiniteParameters(key, "normal", {mean, sd});
	if (sd < 0)
		throw InputError(key + " = {normal = " + list({mean, sd}) + "}: sd = " + formatNumber(sd) +
		                 " is out of range: must be >= 0");
	Distribution d;
	d.m_kind = Kind::Normal;
	d.m_numbers = {mean, sd};
	return d;
}

Distribution Distribution::lognormal(const std::string& key, double mu, double sigma)
{
	requireFiniteParameters(key, "lognormal", {mu, sigma});
	if (sigma < 0)
		throw InputError(key + " = {lognormal = " + list({mu, sigma}) + "}: sigma = " + formatNumber(sigma) +
		                 " is out of range: must be >= 0 (sigma is the standard deviation of ln X)");
	if (mu + kNormalBound * sigma > 700)
		throw InputError(key + " = {lognormal = " + list({mu, sigma}) + "}: mu + 8.57 sigma = " +
		                 formatNumber(mu + kNormalBound * sigma) + " is out of range: must be <= 700 (exp overflows)");
	Distribution d;
	d.m_kind = Kind::Lognormal;
	d.m_numbers = {mu, sigma};
	return d;
}

Distribution Distribution::choice(const std::string& key, const std::vector<double>& values)
{
	if (values.empty()) throw InputError(key + " = {choice = []}: the list is out of range: must hold at least one value");
	requireFiniteParameters(key, "choice", values);
	Distribution d;
	d.m_kind = Kind::Choice;
	d.m_numbers = values;
	return d;
}

Distribution Distribution::choiceText(const std::string& key, const std::vector<std::string>& values)
{
	if (values.empty()) throw InputError(key + " = {choice = []}: the list is out of range: must hold at least one value");
	Distribution d;
	d.m_kind = Kind::Choice;
	d.m_text = true;
	d.m_texts = values;
	return d;
}

bool Distribution::varies() const
{
	switch (m_kind) {
	case Kind::Fixed:
		return false;
	case Kind::Uniform:
	case Kind::Normal:
	case Kind::Lognormal:
		return m_numbers[1] != (m_kind == Kind::Uniform ? m_numbers[0] : 0.0);
	case Kind::Choice:
		return m_text ? m_texts.size() > 1 : m_numbers.size() > 1;
	}
	return false;
}

double Distribution::lowest() const
{
	switch (m_kind) {
	case Kind::Normal:
		return m_numbers[0] - kNormalBound * m_numbers[1];
	case Kind::Lognormal:
		return std::exp(m_numbers[0] - kNormalBound * m_numbers[1]);
	case Kind::Choice:
		return *std::min_element(m_numbers.begin(), m_numbers.end());
	default:
		return m_numbers[0];
	}
}

double Distribution::highest() const
{
	switch (m_kind) {
	case Kind::Uniform:
	case Kind::Fixed:
		return m_numbers.back();
	case Kind::Normal:
		return m_numbers[0] + kNormalBound * m_numbers[1];
	case Kind::Lognormal:
		return std::exp(m_numbers[0] + kNormalBound * m_numbers[1]);
	case Kind::Choice:
		return *std::max_element(m_numbers.begin(), m_numbers.end());
	}
	return m_numbers[0];
}

double Distribution::sample(SampleStream& s) const
{
	switch (m_kind) {
	case Kind::Fixed:
		return m_numbers[0];
	case Kind::Uniform: {
		// lo + (hi - lo) U stays in [lo, hi]; the min guards the rounding of the product
		const double lo = m_numbers[0], hi = m_numbers[1];
		return std::min(hi, lo + (hi - lo) * s.uniform());
	}
	case Kind::Normal:
		return m_numbers[0] + m_numbers[1] * s.normal();
	case Kind::Lognormal:
		return std::exp(m_numbers[0] + m_numbers[1] * s.normal());
	case Kind::Choice: {
		const std::size_t n = m_numbers.size();
		return m_numbers[std::min(n - 1, static_cast<std::size_t>(s.uniform() * static_cast<double>(n)))];
	}
	}
	return m_numbers[0];
}

std::string Distribution::sampleText(SampleStream& s) const
{
	const std::size_t n = m_texts.size();
	if (n == 1) return m_texts[0];
	return m_texts[std::min(n - 1, static_cast<std::size_t>(s.uniform() * static_cast<double>(n)))];
}

std::string Distribution::describe() const
{
	switch (m_kind) {
	case Kind::Fixed:
		return m_text ? "'" + m_texts[0] + "'" : formatNumber(m_numbers[0]);
	case Kind::Uniform:
		return "{uniform = " + list(m_numbers) + "}";
	case Kind::Normal:
		return "{normal = " + list(m_numbers) + "}";
	case Kind::Lognormal:
		return "{lognormal = " + list(m_numbers) + "}";
	case Kind::Choice:
		return "{choice = " + (m_text ? textList(m_texts) : list(m_numbers)) + "}";
	}
	return "";
}

}  // namespace wb
