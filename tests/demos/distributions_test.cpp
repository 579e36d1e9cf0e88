// Tests of demos/common/distributions.cpp: sample moments against the closed forms within stated
// statistical tolerances, the hard bound of the normal samples, the parameter checks, and
// reproducibility from (seed, flight, variable) alone, whatever the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <omp.h>

#include "distributions.h"
#include "windborne/errors.h"

namespace wb {
namespace {

constexpr int kSamples = 100000;

// sample mean and (n - 1) variance of one variable of flights 0..n-1
void moments(const Distribution& d, double& mean, double& var)
{
	double s = 0, s2 = 0;
	for (int i = 0; i < kSamples; ++i) {
		SampleStream st(7, std::uint64_t(i), "x");
		const double x = d.sample(st);
		s += x;
		s2 += x * x;
	}
	mean = s / kSamples;
	var = (s2 - s * s / kSamples) / (kSamples - 1);
}

// the tolerances are 5 standard errors: the sample mean's sd / sqrt(n), the sample variance's
// sqrt((mu4 - sigma^4) / n)
TEST(Distributions, UniformMeanAndVarianceMatchClosedFormWithinFiveStandardErrors)
{
	double m, v;
	moments(Distribution::uniform("x", 2.0, 5.0), m, v);
	const double var = 9.0 / 12.0, mu4 = 81.0 / 80.0;
	EXPECT_NEAR(m, 3.5, 5 * std::sqrt(var / kSamples));
	EXPECT_NEAR(v, var, 5 * std::sqrt((mu4 - var * var) / kSamples));
}

TEST(Distributions, NormalMeanAndVarianceMatchClosedFormWithinFiveStandardErrors)
{
	double m, v;
	moments(Distribution::normal("x", 1.0, 2.0), m, v);
	EXPECT_NEAR(m, 1.0, 5 * 2.0 / std::sqrt(kSamples));
	EXPECT_NEAR(v, 4.0, 5 * std::sqrt(2.0) * 4.0 / std::sqrt(kSamples));
}

TEST(Distributions, LognormalMeanIsExpOfMuPlusHalfSigmaSquared)
{
	const double mu = 1.1, sigma = 0.3;
	double m, v;
	moments(Distribution::lognormal("x", mu, sigma), m, v);
	const double mean = std::exp(mu + 0.5 * sigma * sigma);
	const double var = (std::exp(sigma * sigma) - 1.0) * mean * mean;
	EXPECT_NEAR(m, mean, 5 * std::sqrt(var / kSamples));
	// ln X is normal(mu, sigma)
	double s = 0;
	for (int i = 0; i < kSamples; ++i) {
		SampleStream st(3, std::uint64_t(i), "mass");
		s += std::log(Distribution::lognormal("x", mu, sigma).sample(st));
	}
	EXPECT_NEAR(s / kSamples, mu, 5 * sigma / std::sqrt(kSamples));
}

TEST(Distributions, ChoiceFrequenciesAreEqualWithinFiveStandardErrors)
{
	const Distribution d = Distribution::choiceText("model", {"qs3d", "qs2", "qs1"});
	std::map<std::string, int> count;
	for (int i = 0; i < kSamples; ++i) {
		SampleStream st(11, std::uint64_t(i), "model");
		++count[d.sampleText(st)];
	}
	ASSERT_EQ(count.size(), 3u);
	const double p = 1.0 / 3.0;
	for (const auto& c : count) EXPECT_NEAR(double(c.second) / kSamples, p, 5 * std::sqrt(p * (1 - p) / kSamples)) << c.first;
}

TEST(Distributions, NormalSamplesNeverPassTheBoxMullerBound)
{
	// the bound is reached at U1 = 2^-53, U2 = 0
	EXPECT_NEAR(kNormalBound, std::sqrt(-2.0 * std::log(0x1.0p-53)), 1e-15);
	const Distribution d = Distribution::normal("x", 0.0, 1.0);
	EXPECT_DOUBLE_EQ(d.lowest(), -kNormalBound);
	EXPECT_DOUBLE_EQ(d.highest(), kNormalBound);
	double zmax = 0;
	for (int i = 0; i < kSamples; ++i) {
		SampleStream st(5, std::uint64_t(i), "z");
		zmax = std::max(zmax, std::fabs(st.normal()));
	}
	EXPECT_LE(zmax, kNormalBound);
	EXPECT_GT(zmax, 3.5);  // 1e5 draws pass 3.5 sd with probability 1 - 1e-20
}

TEST(Distributions, UniformSamplesStayInsideTheirInterval)
{
	const Distribution d = Distribution::uniform("x", -90, 90);
	for (int i = 0; i < 20000; ++i) {
		SampleStream st(1, std::uint64_t(i), "alpha0");
		const double a = d.sample(st);
		ASSERT_GE(a, -90.0);
		ASSERT_LE(a, 90.0);
	}
}

TEST(Distributions, ImpossibleParametersAreRefusedNamingTheKey)
{
	auto message = [](auto make) {
		try {
			make();
		} catch (const InputError& e) {
			return std::string(e.what());
		}
		return std::string("no error");
	};
	EXPECT_EQ(message([] { Distribution::uniform("alpha0", 10, -10); }),
	          "alpha0 = {uniform = [10, -10]}: lo = 10 is out of range: must be <= hi = -10");
	EXPECT_EQ(message([] { Distribution::normal("wind", 20, -2); }),
	          "wind = {normal = [20, -2]}: sd = -2 is out of range: must be >= 0");
	EXPECT_NE(message([] { Distribution::lognormal("mass", 1, -0.3); }).find("mass = {lognormal = [1, -0.3]}: sigma = -0.3"),
	          std::string::npos);
	EXPECT_EQ(message([] { Distribution::choice("height", {}); }),
	          "height = {choice = []}: the list is out of range: must hold at least one value");
	EXPECT_EQ(message([] { Distribution::normal("wind", NAN, 1); }),
	          "wind = {normal = [nan, 1]}: parameters must be finite numbers");
}

TEST(Distributions, SameSeedFlightAndVariableGiveTheSameSample)
{
	SampleStream a(42, 17, "alpha0"), b(42, 17, "alpha0"), c(42, 18, "alpha0"), d(42, 17, "yaw"), e(43, 17, "alpha0");
	const double x = a.uniform();
	EXPECT_EQ(x, b.uniform());
	EXPECT_NE(x, c.uniform());
	EXPECT_NE(x, d.uniform());
	EXPECT_NE(x, e.uniform());
}

TEST(Distributions, SamplesDoNotDependOnTheThreadCount)
{
	const Distribution d = Distribution::normal("wind", 20, 2);
	auto draw = [&d](int threads) {
		std::vector<double> v(5000);
#pragma omp parallel for schedule(dynamic, 7) num_threads(threads)
		for (int i = 0; i < int(v.size()); ++i) {
			SampleStream st(9, std::uint64_t(i), "wind");
			v[std::size_t(i)] = d.sample(st);
		}
		return v;
	};
	const std::vector<double> one = draw(1);
	EXPECT_EQ(one, draw(2));
	EXPECT_EQ(one, draw(5));
}

TEST(Distributions, DescribeSpellsTheConfigForm)
{
	EXPECT_EQ(Distribution::uniform("a", -90, 90).describe(), "{uniform = [-90, 90]}");
	EXPECT_EQ(Distribution::choiceText("m", {"qs3d", "qs2"}).describe(), "{choice = ['qs3d', 'qs2']}");
	EXPECT_EQ(Distribution::fixed(3).describe(), "3");
	EXPECT_FALSE(Distribution::uniform("a", 2, 2).varies());
	EXPECT_TRUE(Distribution::lognormal("m", 1, 0.3).varies());
}

}  // namespace
}  // namespace wb
