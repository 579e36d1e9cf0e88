#include "windborne/force_model.h"

#include "windborne/errors.h"
#include "windborne/qs1_model.h"
#include "windborne/qs2_model.h"
#include "windborne/qs3d_model.h"

namespace wb {

namespace {
// Smallest batch evaluated in an OpenMP parallel loop. One quasi-steady load() costs 25-40 ns,
// so 1000 plates are 25-40 us of work, comparable to the fork/join itself: measured on the shared
// 2-core box (QS2, 1000 bodies) the parallel loop took 890 us wall against 112 us serial when the
// machine was loaded (a team thread waits for a time slice); the idle team threads' spin-wait
// adds CPU time on top (and slows the serial work that follows). With one thread the region
// costs little (~0.1 us wall). Best-case (minimum) wall times with 2 threads paid from about
// 4096 bodies (4096: 60 against 105 us; 16384: 391 against 505 us); medians on the loaded box
// did not (16384: 16 ms against 0.5 ms). Hence parallel only from 4096 bodies, and
// OMP_NUM_THREADS=1 is the better choice on a shared machine.
constexpr long long kParallelMinBodies = 4096;
}  // namespace

void QuasiSteadyModel::computeLoads(const AeroContext& ctx, const AeroBody* bodies, AeroLoad* loads,
                                    std::size_t n)
{
	if (n == 0) return;
	// scratch grows only: no allocation per call in steady use
	if (m_x.size() < n)
	{
		m_x.resize(n);
		m_u.resize(n);
	}
	for (std::size_t i = 0; i < n; ++i) m_x[i] = bodies[i].state.x_WP;
	// one batched wind call at all centroids; no wind field means still air
	if (ctx.wind)
		ctx.wind->velocity(ctx.t, m_x.data(), m_u.data(), n);
	else
		for (std::size_t i = 0; i < n; ++i) m_u[i].setValue(0, 0, 0);

	const long long nn = static_cast<long long>(n);
	const double rho = ctx.air_density;
	const btVector3* u = m_u.data();
	if (nn < kParallelMinBodies)
	{
		// serial: no OpenMP runtime call at all
		for (long long i = 0; i < nn; ++i) loads[i] = load(bodies[i].geometry, bodies[i].state, u[i], rho);
		return;
	}
#pragma omp parallel for schedule(static)
	for (long long i = 0; i < nn; ++i)
		loads[i] = load(bodies[i].geometry, bodies[i].state, u[i], rho);
}

void NoAeroModel::computeLoads(const AeroContext&, const AeroBody*, AeroLoad* loads, std::size_t n)
{
	for (std::size_t i = 0; i < n; ++i) loads[i] = AeroLoad();
}

std::vector<std::string> forceModelNames()
{
	return {"none", "qs1", "qs2", "qs3d"};
}

std::unique_ptr<ForceModel> makeForceModel(const std::string& name, const ForceModelOptions& opt)
{
	// one registry line per model
	auto params = [&opt]()
	{
		QsParams p;
		p.cn90 = opt.cn90;
		p.qs3d_spin_axis = opt.qs3d_spin_axis;
		if (!opt.coefficient_file.empty()) p.rotating = RotatingCoefficients::fromCsv(opt.coefficient_file);
		return p;
	};
	if (name == "none") return std::make_unique<NoAeroModel>();
	if (name == "qs1") return std::make_unique<Qs1Model>(params());
	if (name == "qs2") return std::make_unique<Qs2Model>(params());
	if (name == "qs3d") return std::make_unique<Qs3dModel>(params());
	std::string list;
	for (const std::string& m : forceModelNames()) list += (list.empty() ? "" : ", ") + m;
	throw InputError("model = \"" + name + "\" is not known: must be one of " + list);
}

}  // namespace wb
