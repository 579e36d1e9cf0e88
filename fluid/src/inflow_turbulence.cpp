// windborne fluid: random-Fourier-mode synthetic inflow turbulence (see inflow_turbulence.h and
// docs/models/inflow_turbulence.md).
#include "windborne/fluid/inflow_turbulence.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <sstream>

namespace wb::fluid {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kKappaLo = 1e-4;       // lower end of the spectrum tables (k a)
constexpr double kKappaDefault = 1e5;   // k_max a when min_wavelength = 0

// von Karman spectrum shape in kappa = k a (Hinze's form; the constant drops out)
double vkShape(double kappa)
{
	const double k2 = kappa * kappa;
	return k2 * k2 / std::pow(1.0 + k2, 17.0 / 6.0);
}

// int_0^kmax f dkappa and int_0^kmax f / kappa dkappa, trapezoid on a log grid
void spectrumMoments(double kappaMax, double& f1, double& f2)
{
	const int n = 4096;
	const double lo = std::log(kKappaLo), hi = std::log(kappaMax);
	const double h = (hi - lo) / n;
	f1 = 0.0;
	f2 = 0.0;
	for (int i = 0; i <= n; ++i)
	{
		const double kappa = std::exp(lo + i * h);
		const double w = (i == 0 || i == n) ? 0.5 * h : h;
		const double f = vkShape(kappa);
		f1 += w * f * kappa;  // dkappa = kappa dln(kappa)
		f2 += w * f;
	}
	// the part below kKappaLo (f ~ kappa^4) is < 1e-20 and dropped
}

// (sin x - x cos x) / x^3, the isotropic longitudinal kernel (-> 1/3 at x = 0)
double longitudinalKernel(double x)
{
	if (std::fabs(x) < 1e-3)
		return 1.0 / 3.0 - x * x / 30.0;
	return (std::sin(x) - x * std::cos(x)) / (x * x * x);
}

// our own transforms of the raw 64-bit stream (std:: distributions are implementation-defined)
double uniform01(std::mt19937_64& rng)
{
	return double(rng() >> 11) * (1.0 / 9007199254740992.0);  // [0, 1), 53 bits
}

double normal01(std::mt19937_64& rng)
{
	// Box-Muller; 1 - u in (0, 1]
	const double u1 = 1.0 - uniform01(rng);
	const double u2 = uniform01(rng);
	return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

// image g of a vector: cyclic permutation p (0, 1, 2) then reflection of axis s (-1 = none)
Vec3 image(const Vec3& a, int p, int s)
{
	Vec3 b = a;
	if (p == 1)
		b = {a.y(), a.z(), a.x()};
	else if (p == 2)
		b = {a.z(), a.x(), a.y()};
	if (s >= 0)
		b[s] = -b[s];
	return b;
}

void fnv(std::uint64_t& h, const void* data, std::size_t n)
{
	const unsigned char* p = static_cast<const unsigned char*>(data);
	for (std::size_t i = 0; i < n; ++i)
	{
		h ^= p[i];
		h *= 1099511628211ull;
	}
}

std::string hexDouble(double x)
{
	char buf[64];
	std::snprintf(buf, sizeof buf, "%a", x);
	return buf;
}

[[noreturn]] void bad(const std::string& name, double value, const std::string& range)
{
	std::ostringstream msg;
	msg << name << " = " << value << " is out of range: must be " << range;
	throw InputError(msg.str());
}

}  // namespace

double InflowTurbulence::vonKarmanCorrelation(double r, double a)
{
	const double xi = std::fabs(r) / a;
	if (xi < 1e-12)
		return 1.0;
	return std::pow(2.0, 2.0 / 3.0) / std::tgamma(1.0 / 3.0) * std::cbrt(xi) * std::cyl_bessel_k(1.0 / 3.0, xi);
}

double InflowTurbulence::integralScale(double a, double kmax)
{
	double f1 = 0.0, f2 = 0.0;
	spectrumMoments(kmax * a, f1, f2);
	// L = (pi / 2) int E/k dk / u'^2 with u'^2 = (2/3) int E dk
	return 0.75 * kPi * a * f2 / f1;
}

InflowTurbulence::InflowTurbulence(const InflowTurbulenceDef& def) : m_def(def)
{
	// validation, one place
	const Vec3& U = def.mean_velocity_W;
	if (!(U.allFinite()))
		throw InputError("inflow_turbulence.mean_velocity_W is not finite");
	m_speed = U.norm();
	if (!(m_speed > 0.0))
		bad("|inflow_turbulence.mean_velocity_W|", m_speed, "> 0 m/s (the intensity is relative to it)");
	if (!(def.intensity >= 0.0 && def.intensity <= 1.0))
		bad("inflow_turbulence.intensity", def.intensity, "in [0, 1]");
	if (!(def.length_scale > 0.0 && std::isfinite(def.length_scale)))
		bad("inflow_turbulence.length_scale", def.length_scale, "> 0 m");
	if (!(def.min_wavelength >= 0.0 && std::isfinite(def.min_wavelength)))
		bad("inflow_turbulence.min_wavelength", def.min_wavelength, ">= 0 m");
	if (!(def.base_modes >= 1 && def.base_modes <= 4096))
		bad("inflow_turbulence.base_modes", def.base_modes, "in [1, 4096]");
	if (!(def.decorrelation_time >= 0.0 && std::isfinite(def.decorrelation_time)))
		bad("inflow_turbulence.decorrelation_time", def.decorrelation_time, ">= 0 s");
	if (!(def.convection_speed >= 0.0 && std::isfinite(def.convection_speed)))
		bad("inflow_turbulence.convection_speed", def.convection_speed, ">= 0 m/s");
	m_e = (1.0 / m_speed) * U;
	m_uc = def.convection_speed > 0.0 ? def.convection_speed : m_speed;

	// spectrum scale a such that the truncated spectrum has integral scale L
	const double L = def.length_scale;
	if (def.min_wavelength == 0.0)
	{
		m_a = L / integralScale(1.0, kKappaDefault);
		m_kmax = kKappaDefault / m_a;
	}
	else
	{
		m_kmax = 2.0 * kPi / def.min_wavelength;
		// a -> 0 gives L -> (15 pi / 16) / k_max (the k^4 range alone); keep a margin above it
		const double lMin = 1.05 * (15.0 * kPi / 16.0) / m_kmax;
		if (!(L > lMin))
		{
			std::ostringstream msg;
			msg << "inflow_turbulence.length_scale = " << L << " m is out of range: must be > " << lMin
			    << " m for min_wavelength = " << def.min_wavelength << " m (L > 0.49 lambda_min)";
			throw InputError(msg.str());
		}
		// bisection in log a on the monotone a -> integralScale(a, k_max)
		double lo = std::log(1e-6 / m_kmax), hi = std::log(1e6 * L);
		for (int it = 0; it < 200 && hi - lo > 1e-13; ++it)
		{
			const double mid = 0.5 * (lo + hi);
			if (integralScale(std::exp(mid), m_kmax) < L)
				lo = mid;
			else
				hi = mid;
		}
		m_a = std::exp(0.5 * (lo + hi));
	}

	// inverse CDF table of |k| a on a log grid (energy per unit ln kappa: f(kappa) kappa)
	const double kappaMax = m_kmax * m_a;
	const int nt = 4096;
	std::vector<double> lnk(nt + 1), cdf(nt + 1, 0.0);
	const double lo = std::log(kKappaLo), hi = std::log(kappaMax), h = (hi - lo) / nt;
	for (int i = 0; i <= nt; ++i)
		lnk[i] = lo + i * h;
	for (int i = 1; i <= nt; ++i)
	{
		const double k0 = std::exp(lnk[i - 1]), k1 = std::exp(lnk[i]);
		cdf[i] = cdf[i - 1] + 0.5 * h * (vkShape(k0) * k0 + vkShape(k1) * k1);
	}
	for (int i = 0; i <= nt; ++i)
		cdf[i] /= cdf[nt];
	auto inverseCdf = [&](double q)
	{
		const auto it = std::upper_bound(cdf.begin(), cdf.end(), q);
		const int i = std::clamp(int(it - cdf.begin()), 1, nt);
		const double w = (q - cdf[i - 1]) / std::max(cdf[i] - cdf[i - 1], 1e-300);
		return std::exp(lnk[i - 1] + w * h) / m_a;
	};

	// base modes (stratified in the spectrum's CDF), each with its 12 images
	std::mt19937_64 rng(def.seed);
	const int nb = def.base_modes;
	const bool decorrelate = def.decorrelation_time > 0.0;
	m_k.reserve(12 * nb);
	m_sigma.reserve(12 * nb);
	m_tau.reserve(12 * nb);
	m_omega.reserve(12 * nb);
	m_phase.reserve(12 * nb);
	for (int n = 0; n < nb; ++n)
	{
		const double kmag = inverseCdf((n + uniform01(rng)) / nb);
		// direction uniform on the sphere
		const double cz = 2.0 * uniform01(rng) - 1.0, phi = 2.0 * kPi * uniform01(rng);
		const double sz = std::sqrt(std::max(0.0, 1.0 - cz * cz));
		const Vec3 khat{sz * std::cos(phi), sz * std::sin(phi), cz};
		// orthonormal basis (e1, e2) of the plane normal to khat
		const Vec3 helper = std::fabs(khat.x()) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
		Vec3 e1 = khat.cross(helper);
		e1 = (1.0 / e1.norm()) * e1;
		const Vec3 e2 = khat.cross(e1);
		const double t1 = 2.0 * kPi * uniform01(rng), t2 = 2.0 * kPi * uniform01(rng);
		const Vec3 sigma = std::cos(t1) * e1 + std::sin(t1) * e2;
		const Vec3 tau = std::cos(t2) * e1 + std::sin(t2) * e2;
		const Vec3 k = kmag * khat;
		for (int p = 0; p < 3; ++p)
		{
			for (int s = -1; s < 3; ++s)
			{
				m_k.push_back(image(k, p, s));
				m_sigma.push_back(image(sigma, p, s));
				m_tau.push_back(image(tau, p, s));
				m_omega.push_back(decorrelate ? normal01(rng) / def.decorrelation_time : 0.0);
				// an own random phase per image: without it the field would be exactly mirror
				// symmetric about the planes x_i = 0 (and u_y = 0 on y = 0)
				m_phase.push_back(2.0 * kPi * uniform01(rng));
			}
		}
	}
	// every component's realised variance is a^2 / 2 * sum (sigma_i^2 + tau_i^2) = 4 nb a^2
	m_amp = def.intensity * m_speed / std::sqrt(4.0 * nb);

	m_hash = 1469598103934665603ull;
	fnv(m_hash, m_k.data(), m_k.size() * sizeof(Vec3));
	fnv(m_hash, m_sigma.data(), m_sigma.size() * sizeof(Vec3));
	fnv(m_hash, m_tau.data(), m_tau.size() * sizeof(Vec3));
	fnv(m_hash, m_omega.data(), m_omega.size() * sizeof(double));
	fnv(m_hash, m_phase.data(), m_phase.size() * sizeof(double));
	fnv(m_hash, &m_amp, sizeof m_amp);
}

Vec3 InflowTurbulence::fluctuation(const Vec3& x, double t) const
{
	const Vec3 xi = x - (m_uc * t) * m_e;
	Vec3 u = Vec3::Zero();
	for (std::size_t n = 0; n < m_k.size(); ++n)
	{
		const double th = m_k[n].dot(xi) + m_omega[n] * t + m_phase[n];
		const double c = std::cos(th), s = std::sin(th);
		u = u + (c * m_amp) * m_sigma[n] + (s * m_amp) * m_tau[n];
	}
	return u;
}

Vec3 InflowTurbulence::velocity(const Vec3& x, double t) const
{
	return m_def.mean_velocity_W + fluctuation(x, t);
}

Gradient3 InflowTurbulence::fluctuationGradient(const Vec3& x, double t) const
{
	// d/dx_j [sigma_i cos th + tau_i sin th] = (-sigma_i sin th + tau_i cos th) k_j
	const Vec3 xi = x - (m_uc * t) * m_e;
	Gradient3 g{};
	for (std::size_t n = 0; n < m_k.size(); ++n)
	{
		const double th = m_k[n].dot(xi) + m_omega[n] * t + m_phase[n];
		const double c = std::cos(th), s = std::sin(th);
		for (int i = 0; i < 3; ++i)
		{
			const double d = m_amp * (-m_sigma[n][i] * s + m_tau[n][i] * c);
			for (int j = 0; j < 3; ++j)
				g[i][j] += d * m_k[n][j];
		}
	}
	return g;
}

void InflowTurbulence::fillPlane(InflowPlane& plane, double normal_coordinate) const
{
	const int axis = int(plane.face) / 2;
	const int t1 = axis == 0 ? 1 : 0;
	const int t2 = axis == 2 ? 1 : 2;
	const int n1 = plane.n1, n2 = plane.n2;
	if (n1 < 1 || n2 < 1 || !plane.c1 || !plane.c2 || !plane.un || !plane.ut1)
		throw InputError("inflow plane: n1 = " + std::to_string(n1) + ", n2 = " + std::to_string(n2)
			+ " (must be >= 1) or a null coordinate/value pointer");
	const std::size_t nm = m_k.size();
	const double t = plane.t;
	// per-mode phase of the normal coordinate and time; tables of the first tangential phase
	std::vector<double> c1tab(nm * n1), s1tab(nm * n1), a0(nm);
	for (std::size_t n = 0; n < nm; ++n)
	{
		a0[n] = m_k[n][axis] * normal_coordinate - m_uc * t * m_k[n].dot(m_e) + m_omega[n] * t + m_phase[n];
		const double k1 = m_k[n][t1];
		for (int a = 0; a < n1; ++a)
		{
			c1tab[n * n1 + a] = std::cos(k1 * plane.c1[a]);
			s1tab[n * n1 + a] = std::sin(k1 * plane.c1[a]);
		}
	}
	const Vec3& U = m_def.mean_velocity_W;
	const double un0 = U[axis], ut10 = U[t1], ut20 = U[t2];
	// threads only for planes big enough to pay for the parallel region (the machine may be shared)
	const bool parallel = double(nm) * n1 * n2 > 2e6;
#pragma omp parallel if (parallel)
	{
		std::vector<double> acc(3 * std::size_t(n1));
#pragma omp for schedule(static)
		for (int b = 0; b < n2; ++b)
		{
			std::fill(acc.begin(), acc.end(), 0.0);
			double* an = acc.data();
			double* a1 = an + n1;
			double* a2 = a1 + n1;
			for (std::size_t n = 0; n < nm; ++n)
			{
				// theta = X + k_t1 c1, X = a0 + k_t2 c2; angle addition over the c1 table
				const double X = a0[n] + m_k[n][t2] * plane.c2[b];
				const double cx = std::cos(X), sx = std::sin(X);
				const double sg[3] = {m_amp * m_sigma[n][axis], m_amp * m_sigma[n][t1], m_amp * m_sigma[n][t2]};
				const double tu[3] = {m_amp * m_tau[n][axis], m_amp * m_tau[n][t1], m_amp * m_tau[n][t2]};
				const double* ct = &c1tab[n * n1];
				const double* st = &s1tab[n * n1];
				for (int a = 0; a < n1; ++a)
				{
					const double c = cx * ct[a] - sx * st[a];
					const double s = sx * ct[a] + cx * st[a];
					an[a] += sg[0] * c + tu[0] * s;
					a1[a] += sg[1] * c + tu[1] * s;
					a2[a] += sg[2] * c + tu[2] * s;
				}
			}
			for (int a = 0; a < n1; ++a)
			{
				const std::size_t q = a + std::size_t(n1) * b;
				plane.un[q] = un0 + an[a];
				plane.ut1[q] = ut10 + a1[a];
				if (plane.ut2)
					plane.ut2[q] = ut20 + a2[a];
			}
		}
	}
}

InflowPlaneFn InflowTurbulence::planeFunction(std::shared_ptr<const InflowTurbulence> gen,
	double normal_coordinate)
{
	if (!gen)
		throw InputError("inflow turbulence generator is null");
	return [gen, normal_coordinate](InflowPlane& plane) { gen->fillPlane(plane, normal_coordinate); };
}

std::string InflowTurbulence::saveState() const
{
	std::ostringstream s;
	const InflowTurbulenceDef& d = m_def;
	s << "wb_inflow_turbulence 1\n"
	  << "U " << hexDouble(d.mean_velocity_W.x()) << ' ' << hexDouble(d.mean_velocity_W.y()) << ' '
	  << hexDouble(d.mean_velocity_W.z()) << '\n'
	  << "intensity " << hexDouble(d.intensity) << '\n'
	  << "length_scale " << hexDouble(d.length_scale) << '\n'
	  << "min_wavelength " << hexDouble(d.min_wavelength) << '\n'
	  << "base_modes " << d.base_modes << '\n'
	  << "decorrelation_time " << hexDouble(d.decorrelation_time) << '\n'
	  << "convection_speed " << hexDouble(d.convection_speed) << '\n'
	  << "seed " << d.seed << '\n'
	  << "hash " << m_hash << '\n';
	return s.str();
}

void InflowTurbulence::loadState(const std::string& bytes) const
{
	if (bytes != saveState())
	{
		// find the hash line for the message
		const auto pos = bytes.find("hash ");
		const std::string got = pos == std::string::npos ? "none" : bytes.substr(pos + 5, bytes.find('\n', pos) - pos - 5);
		throw InputError("inflow turbulence checkpoint (mode hash " + got + ") was written by a different "
			"generator than this one (mode hash " + std::to_string(m_hash) + "): restart with the same "
			"InflowTurbulenceDef");
	}
}

CheckpointHook InflowTurbulence::checkpointHook(const std::string& name) const
{
	CheckpointHook hook;
	hook.name = name;
	hook.save = [this]() { return saveState(); };
	hook.load = [this](const std::string& bytes) { loadState(bytes); };
	return hook;
}

double InflowTurbulence::realisedStress(int i, int j) const
{
	double s = 0.0;
	for (std::size_t n = 0; n < m_k.size(); ++n)
		s += m_sigma[n][i] * m_sigma[n][j] + m_tau[n][i] * m_tau[n][j];
	return 0.5 * m_amp * m_amp * s;
}

double InflowTurbulence::realisedCorrelation(double r) const
{
	double num = 0.0, den = 0.0;
	for (std::size_t n = 0; n < m_k.size(); ++n)
	{
		const double se = m_sigma[n].dot(m_e), te = m_tau[n].dot(m_e);
		const double w = se * se + te * te;
		num += w * std::cos(m_k[n].dot(m_e) * r);
		den += w;
	}
	return den > 0.0 ? num / den : 1.0;
}

double InflowTurbulence::targetCorrelation(double r) const
{
	// f(r) = 3 int_0^kmax f(kappa) G(kappa r / a) dkappa / int_0^kmax f(kappa) dkappa, Simpson in ln kappa
	const int n = 40000;
	const double lo = std::log(kKappaLo), hi = std::log(m_kmax * m_a), h = (hi - lo) / n;
	const double ra = r / m_a;
	double num = 0.0, den = 0.0;
	for (int i = 0; i <= n; ++i)
	{
		const double kappa = std::exp(lo + i * h);
		const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
		const double f = vkShape(kappa) * kappa;
		num += w * f * longitudinalKernel(kappa * ra);
		den += w * f;
	}
	return 3.0 * num / den;
}

}  // namespace wb::fluid
