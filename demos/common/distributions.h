// windborne demos: the input distributions of a Monte Carlo ensemble (wb_ensemble) and their
// sampling.
//
// A Distribution is one of
//   fixed      one number or one text;
//   uniform    [lo, hi], lo <= hi: density 1 / (hi - lo) on [lo, hi) (lo = hi: the value lo);
//   normal     [mean, sd], sd >= 0: Gaussian of that mean and standard deviation;
//   lognormal  [mu, sigma], sigma >= 0: X = exp(mu + sigma Z), Z standard normal (mu and sigma
//              are the mean and standard deviation of ln X);
//   choice     [v1, v2, ...], a non-empty list of numbers or of texts, each equally likely.
// Samples come from a SampleStream, a local std::mt19937_64 seeded from a hash of (ensemble seed,
// flight index, variable name): the value of one variable of flight i depends on nothing else, so
// an ensemble is the same bit for bit whatever the order, threads or ranks that fly it. The
// transforms are our own (std distributions are implementation-defined): U = (k >> 11) 2^-53
// from one 64-bit draw k, and Box-Muller Z = sqrt(-2 ln U1) cos(2 pi U2) with U1 = 1 - U in
// (0, 1], so |Z| <= kNormalBound = sqrt(2 ln 2^53) = 8.5717 for every sample.
#ifndef WINDBORNE_DEMOS_DISTRIBUTIONS_H
#define WINDBORNE_DEMOS_DISTRIBUTIONS_H

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace wb {

// The largest |Z| Box-Muller can return from 53-bit uniforms.
constexpr double kNormalBound = 8.571674348652905;

// The random numbers of one variable of one flight.
class SampleStream {
public:
	SampleStream(std::uint64_t seed, std::uint64_t flight, const std::string& variable);
	// in [0, 1), a multiple of 2^-53
	double uniform();
	// standard normal, |Z| <= kNormalBound
	double normal();

private:
	std::mt19937_64 m_engine;
};

// SplitMix64's finaliser (Steele, Lea & Flood 2014): a 64-bit mixing function.
std::uint64_t mix64(std::uint64_t x);
// FNV-1a 64-bit hash of a text.
std::uint64_t fnv1a64(const std::string& text);

class Distribution {
public:
	enum class Kind { Fixed, Uniform, Normal, Lognormal, Choice };

	// Each factory checks its parameters and throws InputError naming `key`, e.g.
	// "mass = {normal = [3, -1]}: sd = -1 is out of range: must be >= 0".
	static Distribution fixed(double value);
	static Distribution fixedText(const std::string& value);
	static Distribution uniform(const std::string& key, double lo, double hi);
	static Distribution normal(const std::string& key, double mean, double sd);
	static Distribution lognormal(const std::string& key, double mu, double sigma);
	static Distribution choice(const std::string& key, const std::vector<double>& values);
	static Distribution choiceText(const std::string& key, const std::vector<std::string>& values);

	Kind kind() const { return m_kind; }
	bool isText() const { return m_text; }
	// false for a fixed value (and a choice of one value, a uniform with lo = hi, sd = 0)
	bool varies() const;
	const std::vector<double>& parameters() const { return m_numbers; }  // [value], [lo, hi], [mean, sd], [mu, sigma], or the choices
	const std::vector<std::string>& texts() const { return m_texts; }

	// The smallest and largest value a sample can take (numbers only): a uniform's [lo, hi], a
	// normal's mean -+ kNormalBound sd, a lognormal's exp(mu -+ kNormalBound sigma), a choice's
	// extremes.
	double lowest() const;
	double highest() const;

	double sample(SampleStream& s) const;            // numbers
	std::string sampleText(SampleStream& s) const;   // texts

	// "{uniform = [-90, 90]}", "3", "'qs3d'" (round-trip numbers): the config's spelling.
	std::string describe() const;

private:
	Kind m_kind = Kind::Fixed;
	bool m_text = false;
	std::vector<double> m_numbers;
	std::vector<std::string> m_texts;
};

}  // namespace wb

#endif
