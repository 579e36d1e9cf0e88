// windborne fluid: synthetic inflow turbulence from random Fourier modes.
//
// Method (docs/models/inflow_turbulence.md): a sum of N divergence-free Fourier modes in the
// spirit of Kraichnan (1970) and Smirnov, Shi & Celik (2001), with our own sampling:
//   u'(x, t) = sum_n a [sigma_n cos(theta_n) + tau_n sin(theta_n)],
//   theta_n  = k_n . (x - U_c t e) + omega_n t + psi_n,   sigma_n . k_n = tau_n . k_n = 0,
// so div u' = 0 exactly. e = U / |U| is the mean-flow direction and U_c the convection speed
// (Taylor's frozen turbulence, plus an optional Gaussian decorrelation with time scale T_d:
// omega_n ~ N(0, 1 / T_d^2)).
// - |k_n| is drawn from the von Karman energy spectrum E(k) ~ (k a)^4 / (1 + (k a)^2)^(17/6),
//   truncated at k_max = 2 pi / lambda_min, by stratified inverse-CDF sampling; a is solved so
//   that the longitudinal integral length scale of the truncated spectrum equals the target L.
//   (Untruncated, L = a sqrt(pi) Gamma(5/6) / Gamma(1/3) = 0.7468 a and the longitudinal
//   correlation is f(r) = 2^(2/3) / Gamma(1/3) (r/a)^(1/3) K_(1/3)(r/a).)
// - each random base mode (direction of k uniform on the sphere, sigma and tau uniform in the
//   plane normal to k) is used with its 12 images under the cyclic permutations of the axes and
//   the reflections of one axis. Every image keeps k . sigma = 0, the set stays isotropic, and the
//   realised Reynolds stresses (space-time averages) are EXACTLY (I |U|)^2 delta_ij: no sampling
//   error in the intensity or a spurious shear stress. Each image has its own random phase psi_n;
//   without it the field would be mirror symmetric about the coordinate planes.
// - random numbers: a local std::mt19937_64 seeded from the definition, with our own uniform and
//   Box-Muller transforms (the standard distributions are implementation-defined), so the field is
//   identical on every platform.
// The field is a pure function of (x, t) and the definition: there is no evolving state, and a
// restart reproduces it bit for bit. checkpointHook() stores the definition and a hash of the
// modes and refuses to restart with a different generator.
#ifndef WINDBORNE_FLUID_INFLOW_TURBULENCE_H
#define WINDBORNE_FLUID_INFLOW_TURBULENCE_H

#include "windborne/fluid/grid.h"
#include "windborne/fluid/les.h"
#include "windborne/fluid/solver.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace wb::fluid {

// Definition of the synthetic turbulence (documented defaults; validated in one place, the
// InflowTurbulence constructor).
struct InflowTurbulenceDef
{
	Vec3 mean_velocity_W{10.0, 0.0, 0.0};  // mean air velocity U in WORLD (m/s), |U| > 0
	double intensity = 0.05;        // I = u'_rms / |U| of EVERY component (-), in [0, 1]
	double length_scale = 0.1;      // longitudinal integral length scale L (m), > 0
	double min_wavelength = 0.0;    // smallest wavelength represented lambda_min (m), >= 0;
	                                // 0 = k_max a = 1e5 (effectively untruncated). Use ~ 2-4 dx
	                                // so the grid resolves every mode.
	int base_modes = 128;           // random base modes (each used 12 times), in [1, 4096]
	double decorrelation_time = 0.0;  // T_d (s), >= 0; 0 = frozen turbulence (omega_n = 0)
	double convection_speed = 0.0;  // U_c (m/s), >= 0; 0 = |U|
	std::uint64_t seed = 1;         // seed of the local generator
};

class InflowTurbulence
{
public:
	explicit InflowTurbulence(const InflowTurbulenceDef& def);  // throws InputError

	const InflowTurbulenceDef& def() const { return m_def; }

	// fluctuation u' (m/s) at frame/world point x (m) and time t (s)
	Vec3 fluctuation(const Vec3& x, double t) const;
	// U + u' (m/s)
	Vec3 velocity(const Vec3& x, double t) const;
	// analytic gradient du'_i/dx_j (1/s) at (x, t); its trace is zero to round-off
	Gradient3 fluctuationGradient(const Vec3& x, double t) const;

	// Fill a solver inflow plane (WORLD air velocity U + u') at time plane.t. The points are
	// (normal coordinate, c1[a], c2[b]) on the face's axes (see InflowPlane); normal_coordinate is
	// the face position along its axis (m). Exact, with the per-axis phases factored (angle
	// addition) so the cost is ~10 flops per mode and point. OpenMP over the second axis.
	void fillPlane(InflowPlane& plane, double normal_coordinate) const;

	// A callback for BoundaryDef::inflow_plane; it shares this generator (kept alive by the
	// shared pointer).
	static InflowPlaneFn planeFunction(std::shared_ptr<const InflowTurbulence> gen,
		double normal_coordinate);

	// Checkpoint: the definition in exact (hex-float) text plus a hash of the modes. load()
	// throws InputError when the checkpoint was written by a different generator.
	std::string saveState() const;
	void loadState(const std::string& bytes) const;
	// the hook refers to this generator, which must outlive the solver it is registered with
	CheckpointHook checkpointHook(const std::string& name = "inflow_turbulence") const;

	// --- properties of the realisation and of the target spectrum (tests, docs) ----------------
	int modeCount() const { return int(m_k.size()); }
	double spectrumScale() const { return m_a; }          // a (m)
	double maxWavenumber() const { return m_kmax; }       // k_max (rad/m)
	double amplitude() const { return m_amp; }            // a per mode (m/s)
	std::uint64_t modeHash() const { return m_hash; }
	// space-time averaged Reynolds stress <u'_i u'_j> (m^2/s^2) of the realised modes
	double realisedStress(int i, int j) const;
	// longitudinal correlation f(r) of the realised modes along the mean-flow direction,
	// sum_n w_n cos(k_n . e r) / sum_n w_n with w_n = (sigma_n . e)^2 + (tau_n . e)^2
	double realisedCorrelation(double r) const;
	// ensemble longitudinal correlation of the truncated target spectrum (numerical integral of
	// the isotropic relation f(r) = 2 int E(k) [sin kr/(kr)^3 - cos kr/(kr)^2] dk / u'^2)
	double targetCorrelation(double r) const;
	// closed-form von Karman correlation for scale a (m) (untruncated spectrum)
	static double vonKarmanCorrelation(double r, double a);
	// integral scale (m) of the truncated spectrum for scale a and k_max:
	// L = (pi/2) int E/k dk / int E dk
	static double integralScale(double a, double kmax);

private:
	InflowTurbulenceDef m_def;
	double m_speed = 0.0;   // |U|
	Vec3 m_e = Vec3::Zero();  // U / |U|
	double m_uc = 0.0;      // convection speed
	double m_a = 0.0, m_kmax = 0.0, m_amp = 0.0;
	std::vector<Vec3> m_k, m_sigma, m_tau;
	std::vector<double> m_omega, m_phase;
	std::uint64_t m_hash = 0;
};

}  // namespace wb::fluid

#endif
