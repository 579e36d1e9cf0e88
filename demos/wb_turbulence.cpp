// wb_turbulence: a long record of the turbulent atmospheric wind (wb::cfd::TurbulentWind) at one
// point; writes its one-sided longitudinal spectrum against von Karman's as CSV and PNG and prints
// the intensities and the inertial-range band ratios (docs/models/wind-fields.md, validation).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.h"
#include "canvas.h"
#include "cli.h"
#include "cli11_app.h"
#include "plot.h"
#include "provenance.h"
#include "windborne/fluid/spectrum.h"
#include "windborne/cfd/turbulent_wind.h"
#include "windborne/errors.h"

namespace wb {
namespace {

constexpr double kPi = 3.14159265358979323846;

// von Karman: n S(n) / sigma^2 = 4 f / (1 + (2 pi a/L f)^2)^(5/6), f = n L / U, a = 1.339 L
double vonKarmanReduced(double f)
{
	const double c = 2 * kPi * std::tgamma(1.0 / 3.0) / (std::sqrt(kPi) * std::tgamma(5.0 / 6.0));
	return 4 * f / std::pow(1 + c * c * f * f, 5.0 / 6.0);
}

int run(int argc, char** argv)
{
	CLI::App app("Samples the turbulent wind (mean profile + frozen von Karman fluctuation) at one point over a long\n"
	             "record (Taylor's hypothesis) and compares its longitudinal spectrum with von Karman's. SI units.\n"
	             "Bad input exits with status 2 and one line on stderr.",
	             "wb_turbulence");
	setupToolApp(app, std::string("wb_turbulence ") + windborneVersion());
	cfd::TurbulentWindDef d;
	d.mean.law = ProfileLaw::Power;
	d.mean.exponent = 0.14;
	d.intensity = 0.15;
	d.length_scale = 20.0;
	d.vertical_ratio = 0.55;
	d.lateral_ratio = 0.78;
	d.base_modes = 256;
	long modes = d.base_modes, seed = 7, perTime = 64, record = 1024, segment = 4096;
	double height = 10.0;
	std::string csvPath = "spectrum.csv", plotPath = "spectrum.png";
	Cli11Options o(app);
	o.group("Wind", "power-law mean with exponent 0.14, u_ref at 10 m");
	o.number({"wind", "", "U", "m/s", "mean speed at 10 m"}, d.mean.u_ref, Range::positive());
	o.number({"height", "", "Y", "m", "height of the sampling point"}, height, Range::positive());
	o.number({"intensity", "", "I", "", "sigma_u / U"}, d.intensity, Range::open(0, 1));
	o.number({"length", "", "L", "m", "longitudinal integral length scale"}, d.length_scale, Range::positive());
	o.number({"vertical-ratio", "", "R", "", "sigma_v / sigma_u"}, d.vertical_ratio, Range::open(0, 2));
	o.number({"lateral-ratio", "", "R", "", "sigma_w / sigma_u"}, d.lateral_ratio, Range::open(0, 2));
	o.integer({"modes", "", "N", "", "random base modes (each used 12 times)"}, modes, 1, 4096);
	o.integer({"seed", "", "N", "", "seed of the turbulence"}, seed, 0, 4611686018427387903L);
	o.group("Record", "");
	o.integer({"samples-per-time", "", "N", "", "samples per L/U"}, perTime, 4, 4096);
	o.integer({"record", "", "N", "", "record length in L/U"}, record, 16, 1000000);
	o.integer({"segment", "", "N", "", "Welch segment in samples (a power of two)"}, segment, 16, 1 << 24);
	o.group("Output", "");
	o.text({"csv", "", "FILE", "", "spectrum CSV", "n_L_over_U, nS_over_sigma2 (measured), von_karman"}, csvPath);
	o.text({"plot", "", "FILE", "", "spectrum PNG"}, plotPath);
	if (!parseToolCommandLine(app, argc, argv, std::cout)) return 0;
	d.base_modes = int(modes);
	d.seed = std::uint64_t(seed);
	const cfd::TurbulentWind wind(d);
	const double U = wind.profile().speed(height), L = d.length_scale;
	const double dt = L / U / double(perTime);
	const std::size_t n = std::size_t(perTime) * std::size_t(record);
	if (std::size_t(segment) > n || (segment & (segment - 1)) != 0)
		throw InputError("--segment = " + std::to_string(segment) + " is out of range: must be a power of two <= " +
		                 std::to_string(n) + " samples of the record");
	const std::unique_ptr<AtomicFile> csvFile = std::make_unique<AtomicFile>(csvPath);
	const std::unique_ptr<AtomicFile> pngFile = std::make_unique<AtomicFile>(plotPath);

	// the record: u along the wind, and the three variances
	std::vector<double> u(n);
	double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
	const btVector3 x(0.0, height, 0.0);
	for (std::size_t i = 0; i < n; ++i)
	{
		const btVector3 w = wind.velocityAt(double(i) * dt, x);
		for (int c = 0; c < 3; ++c)
		{
			sum[c] += w[c];
			sum2[c] += w[c] * w[c];
		}
		u[i] = w.x() - U;
	}
	const double sigma = d.intensity * d.mean.u_ref;
	const double target[3] = {sigma, d.vertical_ratio * sigma, d.lateral_ratio * sigma};
	const char* names[3] = {"u", "v", "w"};
	for (int c = 0; c < 3; ++c)
	{
		const double mu = sum[c] / double(n), rms = std::sqrt(sum2[c] / double(n) - mu * mu);
		std::printf("sigma_%s = %.4f m/s, target %.4f m/s, ratio %.4f\n", names[c], rms, target[c], rms / target[c]);
	}

	// the spectrum in reduced form, and the band averages over the inertial range
	const std::vector<double> S = wb::fluid::welchSpectrum(u, dt, std::size_t(segment));
	const double dn = 1.0 / (double(segment) * dt);
	std::ostringstream csv;
	csv << "# wb_turbulence " << windborneVersion() << ": one-sided spectrum of u at y = " << height << " m, U = " << U
	    << " m/s, L = " << L << " m, I = " << d.intensity << ", " << 12 * d.base_modes << " modes, seed " << seed << "\n";
	csv << "n_L_over_U,nS_over_sigma2,von_karman\n";
	csv.precision(8);
	PlotSeries measured, reference;
	for (std::size_t k = 1; k < S.size(); ++k)
	{
		const double f = double(k) * dn * L / U, nS = double(k) * dn * S[k] / (sigma * sigma);
		csv << f << ',' << nS << ',' << vonKarmanReduced(f) << '\n';
		measured.x.push_back(std::log10(f));
		measured.y.push_back(std::log10(nS));
		reference.x.push_back(std::log10(f));
		reference.y.push_back(std::log10(vonKarmanReduced(f)));
	}
	for (double lo : {0.5, 1.5})
	{
		double m = 0, t = 0;
		for (std::size_t k = 1; k < S.size(); ++k)
		{
			const double f = double(k) * dn * L / U;
			if (f < lo || f >= 3 * lo) continue;
			m += S[k];
			t += vonKarmanReduced(f) / (double(k) * dn) * sigma * sigma;
		}
		std::printf("band n L/U in [%.1f, %.1f): measured / von Karman = %.4f\n", lo, 3 * lo, m / t);
	}
	// averages over tenth-of-a-decade bins (the modes are discrete lines)
	PlotSeries binned;
	for (double lf = std::floor(std::log10(dn * L / U) * 10) / 10; lf < std::log10(S.size() * dn * L / U); lf += 0.1)
	{
		double m = 0;
		int count = 0;
		for (std::size_t k = 1; k < S.size(); ++k)
		{
			const double f = double(k) * dn * L / U;
			if (std::log10(f) < lf || std::log10(f) >= lf + 0.1) continue;
			m += double(k) * dn * S[k] / (sigma * sigma);
			++count;
		}
		if (count == 0) continue;
		binned.x.push_back(lf + 0.05);
		binned.y.push_back(std::log10(m / count));
	}
	Plot plot;
	plot.title = "Longitudinal spectrum at a point vs von Karman";
	plot.xLabel = "log10(n L / U)";
	plot.yLabel = "log10(n S_u / sigma_u^2)";
	plot.yMin = -3.0;
	measured.color = {170, 190, 230};
	measured.label = "TurbulentWind, Welch";
	binned.color = {20, 60, 170};
	binned.thickness = 2;
	binned.marker = Marker::FilledCircle;
	binned.label = "tenth-decade averages";
	reference.color = {200, 40, 40};
	reference.thickness = 2;
	reference.dashed = true;
	reference.label = "von Karman";
	plot.series = {measured, binned, reference};
	plot.legend = LegendCorner::BottomLeft;
	Canvas canvas(900, 600);
	drawPlot(canvas, 0, 0, 900, 600, plot);
	const std::string png = canvas.encodePng();
	csvFile->stream() << csv.str();
	pngFile->stream().write(png.data(), static_cast<std::streamsize>(png.size()));
	csvFile->commit();
	try {
		pngFile->commit();
	} catch (...) {
		std::remove(csvPath.c_str());
		throw;
	}
	std::printf("wb_turbulence: wrote %s, %s\n", csvPath.c_str(), plotPath.c_str());
	return 0;
}

}  // namespace
}  // namespace wb

int main(int argc, char** argv)
{
	return wb::runToolMain("wb_turbulence", wb::run, argc, argv);
}
