// bench_fluid_cavity: lid-driven cavity, windborne against OpenFOAM's icoFoam on the same grid.
//
//   bench_fluid_cavity [--n 256] [--re 100] [--dt 0.002] [--steps 200]
//                      [--steady-n 128] [--steady-time 60] [--no-steady] [--no-openfoam]
//                      [--threads 1] [--viscous both|explicit|implicit] [--case-dir DIR] [--out DIR]
//                      [--no-timing] [--foam-u FILE]
//
// 1. Timing: n^2 cells, Re, 200 steps of dt = 0.002 (Co = 0.51 at 256^2) for icoFoam (PISO with 2
//    correctors, GAMG pressure; case files bench/openfoam/cavity256, our own dictionaries).
//    windborne runs twice (--viscous both): with the Crank-Nicolson viscous term
//    (SolverDef::implicit_viscosity) at the same dt and steps, and with the explicit viscous term,
//    which above its limit (dt nu (2/h^2) <= 0.4125) takes the largest stable fixed dt (viscous
//    number 0.4) and covers the SAME physical time (steps * dt) with more steps. Printed: wall and
//    CPU time, ns/cell/step, and the ratios per cell-step and for the same physical time.
// 2. Accuracy: both codes run to --steady-time on a --steady-n grid (icoFoam at dt = 0.51 / n; ours
//    at the same fixed dt with the Crank-Nicolson viscous term, or adaptive at CFL 0.5 with the
//    explicit one, --viscous explicit); max |u - u_Ghia| on x = 0.5 and max |v - v_Ghia| on y = 0.5 over the
//    interior points of Ghia, Ghia & Shin (1982) Tables I and II (Re 100, 400, 1000; demos/common/ghia1982.h, from
//    as transcribed in Ghia et al.'s Tables I and II). Both codes are post-processed identically from
//    cell-centred velocities at fourth order (centreline() below: 4-point midpoint formula across
//    the line, cubic Lagrange interpolation along it through the cell centres and the wall values),
//    and both cell-centred fields are written to --out for re-analysis.
//    The change of the fields over the last time unit is printed as the steadiness check.
//
// OpenFOAM is used only when `icoFoam` and `blockMesh` are on PATH (Debian package `openfoam`,
// WM_PROJECT_DIR=/usr/share/openfoam); otherwise the bench says so and prints our side only.
#include "windborne/fluid/solver.h"

#include "atomic_file.h"
#include "cli.h"
#include "cli11_app.h"
#include "provenance.h"
#include "ghia1982.h"
#include "process_clock.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

using namespace wb::fluid;

namespace {

// cell-centred velocity of an n x n cavity, index i + n j
struct CellField
{
	int n = 0;
	std::vector<double> u, v;
};

// profile along a centre line through the cell centres, with the wall values at both ends
// axis 0: u(y) on x = 0.5; axis 1: v(x) on y = 0.5. Both codes are post-processed by this one
// function, at fourth order so that the post-processing error (h^4) stays far below the solutions'
// second-order error: for even n the line x = 0.5 (or y = 0.5) lies between two cell rows and is
// reached by the 4-point midpoint formula (-a0 + 9 a1 + 9 a2 - a3) / 16; along the line the value
// at s is the cubic Lagrange interpolant through the 4 nearest nodes (cell centres and the walls,
// whose spacing is h/2).
double centreline(const CellField& f, int axis, double s)
{
	const int n = f.n;
	auto at = [&](int across, int along) { return axis == 0 ? f.u[across + n * along] : f.v[along + n * across]; };
	auto val = [&](int c)  // value on the centre line at cell-centre index c along it
	{
		if (n % 2 == 1)
			return at(n / 2, c);
		const int m = n / 2;
		return (-at(m - 2, c) + 9.0 * at(m - 1, c) + 9.0 * at(m, c) - at(m + 1, c)) / 16.0;
	};
	const double wallHi = axis == 0 ? 1.0 : 0.0;  // the lid at y = 1 moves with u = 1
	const double h = 1.0 / n;
	// nodes k = 0..n+1: the wall s = 0, the cell centres (k - 1/2) h, the wall s = 1
	auto node = [&](int k) { return k == 0 ? 0.0 : (k == n + 1 ? 1.0 : (k - 0.5) * h); };
	auto nodeVal = [&](int k) { return k == 0 ? 0.0 : (k == n + 1 ? wallHi : val(k - 1)); };
	int k0 = int(std::floor(s / h + 0.5));  // node at or below s
	k0 = std::clamp(k0 - 1, 0, n - 2);    // first of the 4 nodes (k0 .. k0 + 3)
	double sum = 0.0;
	for (int a = k0; a < k0 + 4; ++a)
	{
		double w = 1.0;
		for (int b = k0; b < k0 + 4; ++b)
			if (b != a)
				w *= (s - node(b)) / (node(a) - node(b));
		sum += w * nodeVal(a);
	}
	return sum;
}

// the centre-line profiles (201 points) and the whole cell-centred field of one code, each file
// written atomically
void writeProfiles(const std::string& out, const std::string& suffix, const CellField& f)
{
	std::ostringstream pu, pv, fld;
	pu.precision(10);
	pv.precision(10);
	fld.precision(12);
	pu << "y,u\n";
	pv << "x,v\n";
	for (int q = 0; q <= 200; ++q)
	{
		const double s = q / 200.0;
		pu << s << "," << centreline(f, 0, s) << "\n";
		pv << s << "," << centreline(f, 1, s) << "\n";
	}
	fld << "x,y,u,v\n";
	for (int j = 0; j < f.n; ++j)
		for (int i = 0; i < f.n; ++i)
			fld << (i + 0.5) / f.n << "," << (j + 0.5) / f.n << "," << f.u[i + f.n * j] << "," << f.v[i + f.n * j] << "\n";
	wb::writeFileAtomically(out + "/cavity_u_centerline" + suffix + ".csv", pu.str());
	wb::writeFileAtomically(out + "/cavity_v_centerline" + suffix + ".csv", pv.str());
	wb::writeFileAtomically(out + "/cavity_cells" + suffix + ".csv", fld.str());
}

void ghiaError(const CellField& f, double re, double& eu, double& ev)
{
	namespace ghia = wb::ghia1982;
	const int table = ghia::tableIndex(re);
	eu = ev = NAN;
	if (table < 0)
		return;
	eu = ev = 0.0;
	for (int q = 0; q < ghia::kPoints; ++q)
	{
		eu = std::max(eu, std::fabs(centreline(f, 0, ghia::kY[q]) - ghia::kU[table][q]));
		if (ghia::vUsable(table, q))
			ev = std::max(ev, std::fabs(centreline(f, 1, ghia::kX[q]) - ghia::kV[table][q]));
	}
}

// max difference of two solutions' centre-line profiles (axis as in centreline()), at 401 points
double lineDifference(const CellField& a, const CellField& b, int axis)
{
	double m = 0.0;
	for (int q = 0; q <= 400; ++q)
		m = std::max(m, std::fabs(centreline(a, axis, q / 400.0) - centreline(b, axis, q / 400.0)));
	return m;
}

// the Ghia-error ratio and the centre-line difference of a steady icoFoam field against ours (Ghia
// errors eu, ev), and both profiles written to --out
void compareWithIcoFoam(const CellField& ours, const CellField& foam, double eu, double ev, double eu2, double ev2,
	const std::string& out)
{
	std::printf("  Ghia error ratio icoFoam / windborne: u %.2f, v %.2f (>= 1: ours equal or smaller)\n", eu2 / eu, ev2 / ev);
	std::printf("  max |windborne - icoFoam| on the centre lines: u %.2e, v %.2e\n", lineDifference(ours, foam, 0),
		lineDifference(ours, foam, 1));
	if (!out.empty())
		writeProfiles(out, "_icofoam", foam);
}

double maxChange(const CellField& a, const CellField& b)
{
	double m = 0.0;
	for (std::size_t q = 0; q < a.u.size(); ++q)
		m = std::max({m, std::fabs(a.u[q] - b.u[q]), std::fabs(a.v[q] - b.v[q])});
	return m;
}

// ---------------------------------------------------------------------------- windborne side
SolverDef cavityDef(int n, double re, int threads, bool implicitViscosity)
{
	SolverDef d;
	d.grid.dim = 2;
	d.grid.nx = d.grid.ny = n;
	d.grid.lx = d.grid.ly = 1.0;
	for (auto& bc : d.bc)
		bc.type = BcType::Wall;
	d.bc[int(Face::YMax)].wall_velocity_W = {1.0, 0.0, 0.0};
	d.nu = 1.0 / re;
	d.cfl = 0.5;
	d.threads = threads;
	d.implicit_viscosity = implicitViscosity;
	return d;
}

CellField cellField(const Solver& s)
{
	CellField f;
	f.n = s.grid().nx;
	std::vector<double> w;
	s.cellVelocity(f.u, f.v, w);
	return f;
}

struct OurRun
{
	double wall = 0.0, cpu = 0.0, dt = 0.0;
	long steps = 0;
	bool dtReduced = false;
};

// fixed-dt run of `physicalTime` seconds; with the explicit viscous term dt is reduced to the
// viscous limit when needed
OurRun runOursFixed(int n, double re, double dt, double physicalTime, int threads, bool implicitViscosity)
{
	Solver s(cavityDef(n, re, threads, implicitViscosity));
	s.applyBoundaryConditions(0.0);
	OurRun r;
	const double h = 1.0 / n, dtVisc = 0.4 / ((1.0 / re) * 2.0 / (h * h));
	r.dt = dt;
	if (!implicitViscosity && dt > dtVisc)
	{
		r.dt = physicalTime / std::ceil(physicalTime / dtVisc);
		r.dtReduced = true;
	}
	r.steps = long(std::lround(physicalTime / r.dt));
	const double t0 = wb::wallSeconds(), c0 = wb::processCpuSeconds();
	for (long m = 0; m < r.steps; ++m)
		s.step(r.dt);
	r.wall = wb::wallSeconds() - t0;
	r.cpu = wb::processCpuSeconds() - c0;
	return r;
}

// run to tEnd with a fixed dt (dtFixed > 0, the icoFoam step) or the adaptive dt (dtFixed = 0);
// returns the final field and the field one time unit earlier, and the largest Courant number
void runOursSteady(int n, double re, double tEnd, int threads, bool implicitViscosity, double dtFixed, CellField& last,
	CellField& prev, double& wall, long& steps, double& maxCourant)
{
	Solver s(cavityDef(n, re, threads, implicitViscosity));
	s.applyBoundaryConditions(0.0);
	const double t0 = wb::wallSeconds();
	bool havePrev = false;
	maxCourant = 0.0;
	while (s.time() < tEnd - 1e-12)
	{
		if (!havePrev && s.time() >= tEnd - 1.0 - 1e-12)
		{
			prev = cellField(s);
			havePrev = true;
		}
		const double dt = std::min(dtFixed > 0.0 ? dtFixed : s.adaptiveDt(), tEnd - s.time());
		if (s.stepCount() % 100 == 0)
			maxCourant = std::max(maxCourant, s.courant(dt));
		s.step(dt);
	}
	wall = wb::wallSeconds() - t0;
	steps = long(s.stepCount());
	last = cellField(s);
}

// ---------------------------------------------------------------------------- OpenFOAM side
bool haveOpenFoam()
{
	return std::system("command -v icoFoam >/dev/null 2>&1 && command -v blockMesh >/dev/null 2>&1") == 0;
}

std::string readFile(const std::string& path)
{
	std::ifstream f(path);
	if (!f)
		throw std::runtime_error("cannot read " + path);
	return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void writeFile(const std::string& path, const std::string& text)
{
	std::ofstream f(path);
	f << text;
	if (!f)
		throw std::runtime_error("cannot write " + path);
}

// replace the value of "key value;" entries in an OpenFOAM dictionary
void setEntry(const std::string& path, const std::string& key, const std::string& value)
{
	std::string text = readFile(path);
	// a line that starts with the key (comment lines start with //)
	const std::regex re("(^|\\n)([ \\t]*" + key + "[ \\t]+)[^;\\n]*;");
	std::smatch m;
	if (!std::regex_search(text, m, re))
		throw std::runtime_error("no entry '" + key + "' in " + path);
	const std::size_t start = std::size_t(m.position(0)) + m.length(1) + m.length(2);
	const std::size_t end = std::size_t(m.position(0)) + m.length(0);
	text = text.substr(0, start) + value + ";" + text.substr(end);
	writeFile(path, text);
}

std::string fmt(double x)
{
	char b[64];
	std::snprintf(b, sizeof b, "%.10g", x);
	return b;
}

int run(const std::string& cmd)
{
	return std::system(cmd.c_str());
}

// copy the template case and set grid, nu, dt, end time and write interval
std::string prepareCase(const std::string& templ, int n, double re, double dt, double endTime, long writeEvery)
{
	char dirTemplate[] = "/tmp/wb_bench_cavity_XXXXXX";
	const char* dir = mkdtemp(dirTemplate);
	if (!dir)
		throw std::runtime_error("mkdtemp failed");
	const std::string d = dir;
	if (run("cp -r '" + templ + "/.' '" + d + "/'") != 0)
		throw std::runtime_error("cannot copy the case " + templ);
	setEntry(d + "/system/blockMeshDict", "nCells", std::to_string(n));
	setEntry(d + "/system/controlDict", "deltaT", fmt(dt));
	setEntry(d + "/system/controlDict", "endTime", fmt(endTime));
	setEntry(d + "/system/controlDict", "writeInterval", std::to_string(writeEvery));
	setEntry(d + "/constant/transportProperties", "nu", "[0 2 -1 0 0 0 0] " + fmt(1.0 / re));
	if (run("cd '" + d + "' && blockMesh > log.blockMesh 2>&1") != 0)
		throw std::runtime_error("blockMesh failed; see " + d + "/log.blockMesh");
	return d;
}

// numeric time directories, ascending
std::vector<std::pair<double, std::string>> timeDirs(const std::string& caseDir)
{
	std::vector<std::pair<double, std::string>> out;
	DIR* dp = opendir(caseDir.c_str());
	if (!dp)
		return out;
	while (dirent* e = readdir(dp))
	{
		const std::string name = e->d_name;
		char* end = nullptr;
		const double t = std::strtod(name.c_str(), &end);
		if (!name.empty() && end && *end == '\0' && t > 0.0)
			out.emplace_back(t, name);
	}
	closedir(dp);
	std::sort(out.begin(), out.end());
	return out;
}

// internalField of a volVectorField written in ascii (blockMesh order: x fastest, then y)
CellField readU(const std::string& path, int n)
{
	const std::string text = readFile(path);
	std::size_t p = text.find("internalField");
	if (p == std::string::npos)
		throw std::runtime_error("no internalField in " + path);
	p = text.find("List<vector>", p);
	if (p == std::string::npos)
		throw std::runtime_error("internalField of " + path + " is not a nonuniform list");
	std::istringstream in(text.substr(p + 12));
	long count = 0;
	in >> count;
	if (count != long(n) * n)
		throw std::runtime_error(path + ": " + std::to_string(count) + " cells, expected " + std::to_string(n * n));
	CellField f;
	f.n = n;
	f.u.resize(count);
	f.v.resize(count);
	char c;
	in >> c;  // (
	for (long q = 0; q < count; ++q)
	{
		double w;
		in >> c >> f.u[q] >> f.v[q] >> w >> c;
	}
	if (!in)
		throw std::runtime_error("parse error in " + path);
	return f;
}

// wall seconds of the icoFoam process; its CPU seconds (user + system) in cpu
double runFoam(const std::string& caseDir, double& cpu)
{
	const double t0 = wb::wallSeconds(), c0 = wb::childrenCpuSeconds();
	if (run("cd '" + caseDir + "' && icoFoam > log.icoFoam 2>&1") != 0)
		throw std::runtime_error("icoFoam failed; see " + caseDir + "/log.icoFoam");
	cpu = wb::childrenCpuSeconds() - c0;
	return wb::wallSeconds() - t0;
}

std::string sourceDir()
{
	std::string f = __FILE__;
	const auto slash = f.rfind('/');
	return slash == std::string::npos ? "." : f.substr(0, slash);
}

int run(int argc, char** argv)
{
	std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress is visible when piped to a file
	long nOpt = 256, steadyNOpt = 128, threadsOpt = 1, steps = 200;
	double re = 100.0, dt = 0.002, steadyTime = 60.0;  // t = 60: icoFoam is still changing by 6e-5 per time unit at t = 20 (128^2)
	bool noSteady = false, noFoam = false, noTiming = false;
	std::string foamU;  // --foam-u: post-process this icoFoam U file instead of running the steady icoFoam case
	std::string viscous = "both";
	std::string caseDir = sourceDir() + "/openfoam/cavity256", out;
	CLI::App app("bench_fluid_cavity: the lid-driven cavity against icoFoam, time and accuracy.", "bench_fluid_cavity");
	wb::setupToolApp(app, std::string("bench_fluid_cavity ") + wb::windborneVersion());
	wb::Cli11Options o(app);
	o.integer({"n", "", "N", "", "cells per side of the timed run"}, nOpt, 8, 4096);
	o.number({"re", "", "RE", "", "Reynolds number"}, re, wb::Range::positive());
	o.number({"dt", "", "DT", "s", "time step of the timed run"}, dt, wb::Range::positive());
	o.integer({"steps", "", "K", "", "steps of the timed run"}, steps, 1, 100000000);
	o.integer({"steady-n", "", "N", "", "cells per side of the accuracy run"}, steadyNOpt, 8, 4096);
	o.number({"steady-time", "", "T", "s", "end time of the accuracy run"}, steadyTime, wb::Range::above(1.0));
	o.flag({"no-steady", "", "", "", "skip the accuracy run"}, noSteady);
	o.flag({"no-openfoam", "", "", "", "skip icoFoam"}, noFoam);
	o.flag({"no-timing", "", "", "", "skip the timing"}, noTiming);
	o.text({"foam-u", "", "FILE", "", "post-process this icoFoam U file instead of running the steady icoFoam case"}, foamU);
	o.choice({"viscous", "", "TERM", "", "viscous term of our runs"}, viscous, {"both", "explicit", "implicit"});
	o.integer({"threads", "", "T", "", "OpenMP threads of our runs"}, threadsOpt, 1, 1024);
	o.text({"case-dir", "", "DIR", "", "the icoFoam case"}, caseDir);
	o.text({"out", "", "DIR", "", "folder for the accuracy run's fields"}, out);
	if (!wb::parseToolCommandLine(app, argc, argv, std::cout))
		return 0;
	const int n = int(nOpt), steadyN = int(steadyNOpt), threads = int(threadsOpt);
	const bool steady = !noSteady, foam = !noFoam, timing = !noTiming;
	const bool implicitSteady = viscous != "explicit";
	const bool foamThere = foam && haveOpenFoam();
	if (foam && !foamThere)
		std::printf("OpenFOAM (icoFoam, blockMesh) is NOT on PATH: install the Debian package `openfoam` to run the baseline; printing windborne only\n");
	if (foamThere && !std::getenv("WM_PROJECT_DIR"))
		setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 0);
	const double T = steps * dt, cells = double(n) * n;
	std::printf("bench_fluid_cavity: lid-driven cavity Re %g, %d^2 cells, %ld steps of dt %g (t = %g), Co = %.3f\n", re, n, steps, dt, T, dt * n);
	std::printf("load average: %s (2 cores shared: wall times inflate under load; the CPU-second ratio is the steadier figure)\n", wb::loadAverage().c_str());

	// 1. timing: windborne with the explicit viscous term (dt cut to its limit) and/or with the
	// Crank-Nicolson viscous term at the benchmark's dt
	if (timing)
	{
		std::vector<std::pair<std::string, OurRun>> runs;
		if (viscous != "implicit")
			runs.emplace_back("explicit viscous", runOursFixed(n, re, dt, T, threads, false));
		if (viscous != "explicit")
			runs.emplace_back("Crank-Nicolson viscous", runOursFixed(n, re, dt, T, threads, true));
		std::printf("\n");
		for (const auto& [name, r] : runs)
			std::printf("windborne, %s (%d thread%s): %ld steps of dt %.4g%s, wall %.3f s (CPU %.3f s), %.1f ns/cell/step wall\n",
				name.c_str(), threads, threads > 1 ? "s" : "", r.steps, r.dt,
				r.dtReduced ? " (explicit viscous limit: dt nu 2/h^2 = 0.4)" : "", r.wall, r.cpu, 1e9 * r.wall / (cells * r.steps));
		if (foamThere)
		{
			try
			{
				const std::string d = prepareCase(caseDir, n, re, dt, T, steps);
				double cpuF = 0.0;
				const double wall = runFoam(d, cpuF);
				const double foamNs = 1e9 * wall / (cells * steps);
				std::printf("icoFoam (1 process, PISO 2 correctors, GAMG p): %ld steps of dt %g, wall %.3f s (CPU %.3f s; incl. start-up), %.1f ns/cell/step wall\n",
					steps, dt, wall, cpuF, foamNs);
				std::printf("anchor (docs/validation/fluid.md): icoFoam 30.8 s for 200 steps at 256^2, ~2,350 ns/cell/step\n");
				for (const auto& [name, r] : runs)
				{
					const double oursNs = 1e9 * r.wall / (cells * r.steps);
					std::printf("ratio icoFoam / windborne (%s), wall: per cell-step %.2f, same physical time t = %g: %.2f (target >= 10)\n",
						name.c_str(), foamNs / oursNs, T, wall / r.wall);
					std::printf("ratio icoFoam / windborne (%s), CPU seconds: per cell-step %.2f, same physical time %.2f\n",
						name.c_str(), (cpuF / steps) / (r.cpu / r.steps), cpuF / r.cpu);
				}
				run("rm -rf '" + d + "'");
			}
			catch (const std::exception& e)
			{
				std::printf("icoFoam run failed: %s\n", e.what());
			}
		}
	}

	// 2. steady-state accuracy
	if (steady)
	{
		std::printf("\nsteady state on %d^2 to t = %g (Ghia et al. 1982 Re %g), windborne with the %s viscous term:\n",
			steadyN, steadyTime, re, implicitSteady ? "Crank-Nicolson" : "explicit");
		CellField last, prev;
		double wall = 0.0;
		long st = 0;
		const double cpu0 = wb::processCpuSeconds();
		// with the Crank-Nicolson viscous term ours takes icoFoam's fixed step (same dt, same steps);
		// with the explicit one the adaptive step (the viscous limit)
		const double dtF = 0.51 / steadyN;  // icoFoam's step: Co = 0.51 as in the timing run
		double maxCo = 0.0;
		runOursSteady(steadyN, re, steadyTime, threads, implicitSteady, implicitSteady ? dtF : 0.0, last, prev, wall, st, maxCo);
		const double cpuOurs = wb::processCpuSeconds() - cpu0;
		double eu, ev;
		ghiaError(last, re, eu, ev);
		std::printf("  windborne: %ld %s steps (max Courant sum %.2f), wall %.2f s (CPU %.2f s), max|u-u_Ghia| %.4f, max|v-v_Ghia| %.4f, max change over the last time unit %.2e\n",
			st, implicitSteady ? "fixed" : "adaptive", maxCo, wall, cpuOurs, eu, ev, maxChange(last, prev));
		if (!out.empty())
			writeProfiles(out, "", last);
		if (!foamU.empty())
		{
			// an earlier icoFoam result (e.g. the U file of this bench's own steady case), post-processed
			// exactly as a fresh run would be
			const CellField fl = readU(foamU, steadyN);
			double eu2, ev2;
			ghiaError(fl, re, eu2, ev2);
			std::printf("  icoFoam (from %s): max|u-u_Ghia| %.4f, max|v-v_Ghia| %.4f\n", foamU.c_str(), eu2, ev2);
			compareWithIcoFoam(last, fl, eu, ev, eu2, ev2, out);
		}
		else if (foamThere)
		{
			try
			{
				const long total = long(std::lround(steadyTime / dtF));
				const long every = long(std::lround(1.0 / dtF));
				const std::string d = prepareCase(caseDir, steadyN, re, dtF, total * dtF, every);
				double cpuF = 0.0;
				const double wallF = runFoam(d, cpuF);
				const auto dirs = timeDirs(d);
				if (dirs.size() < 2)
					throw std::runtime_error("fewer than two time directories in " + d);
				const CellField fl = readU(d + "/" + dirs.back().second + "/U", steadyN);
				const CellField fp = readU(d + "/" + dirs[dirs.size() - 2].second + "/U", steadyN);
				double eu2, ev2;
				ghiaError(fl, re, eu2, ev2);
				std::printf("  icoFoam:   %ld steps of dt %.5f, wall %.2f s (CPU %.2f s), max|u-u_Ghia| %.4f, max|v-v_Ghia| %.4f, max change over the last %g time units %.2e\n",
					total, dtF, wallF, cpuF, eu2, ev2, dirs.back().first - dirs[dirs.size() - 2].first, maxChange(fl, fp));
				compareWithIcoFoam(last, fl, eu, ev, eu2, ev2, out);
				std::printf("  time to steady state: icoFoam / windborne = %.2f wall, %.2f CPU\n", wallF / wall, cpuF / cpuOurs);
				run("rm -rf '" + d + "'");
			}
			catch (const std::exception& e)
			{
				std::printf("  icoFoam steady run failed: %s\n", e.what());
			}
		}
	}
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("bench_fluid_cavity", run, argc, argv);
}
